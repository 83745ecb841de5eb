/*
 * bendrig design DESIGN [-o DIR] [--model M] [--[no-]circulation]: the main job.
 * Runs everything for one design and writes into DIR (default
 * ./DESIGNNAME-out/): report.pdf, layout.pdf, size.csv, drag.csv,
 * check.txt, and hkl.csv when the design has a simulation block.  Every
 * file is first written into a private staging directory inside DIR and
 * moved into place only when all of them are done, so a failure leaves no
 * partial files.  Prints a short summary; the exit status is that of
 * `bendrig check` (1 when no pipe pair passes).
 */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cmd.h"
#include "design.h"
#include "drag.h"
#include "layout.h"
#include "report.h"

/* A step taking longer than this (s) gets a progress line on stderr. */
#define DESIGN_PROGRESS_AFTER 1.0
/* Most output files of one run. */
#define DESIGN_MAX_FILES 8

extern const struct cmd_entry cmd_design_entry;

/* The files of one run: staged in stage/, moved to dir/ at the end. */
struct design_out {
    char dir[2048];
    char stage[2100];
    int made_dir; /* 1 when this run created dir */
    int nfile;
    char file[DESIGN_MAX_FILES][32];
};

/* Seconds since t0 on the monotonic clock. */
static double since(const struct timespec *t0)
{
    struct timespec t;

    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - t0->tv_sec) + 1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

/* Say on stderr how long a slow step took. */
static void progress(const char *step, const struct timespec *t0)
{
    double s = since(t0);

    if (s > DESIGN_PROGRESS_AFTER)
        fprintf(stderr, "bendrig: design: %s took %.1f s\n", step, s);
}

/* The default output directory: the design file's base name without .yaml, plus "-out". */
static void default_dir(const char *path, char *buf, size_t n)
{
    const char *b = strrchr(path, '/');
    size_t len;

    b = b ? b + 1 : path;
    len = strlen(b);
    if (len > 5 && strcmp(b + len - 5, ".yaml") == 0)
        len -= 5;
    else if (len > 4 && strcmp(b + len - 4, ".yml") == 0)
        len -= 4;
    if (len > n - 5)
        len = n - 5;
    memcpy(buf, b, len);
    memcpy(buf + len, "-out", 5);
}

/* Create dir (if needed) and a staging directory inside it; 0, or -1 with d set. */
static int out_begin(struct design_out *o, const char *dir, struct diag *d)
{
    struct stat sb;

    memset(o, 0, sizeof *o);
    if (strlen(dir) >= sizeof o->dir - 32)
        return diag_set(d, EXIT_SYSTEM, dir, 0, 0, "output directory path is too long");
    strcpy(o->dir, dir);
    if (stat(dir, &sb) == 0) {
        if (!S_ISDIR(sb.st_mode))
            return diag_set(d, EXIT_SYSTEM, dir, 0, 0, "cannot write the results: not a directory");
    } else if (mkdir(dir, 0777) != 0) {
        return diag_set(d, EXIT_SYSTEM, dir, 0, 0, "cannot create the output directory: %s",
                        strerror(errno));
    } else {
        o->made_dir = 1;
    }
    snprintf(o->stage, sizeof o->stage, "%s/.bendrig-XXXXXX", dir);
    if (mkdtemp(o->stage) == NULL) {
        int e = errno;
        if (o->made_dir)
            rmdir(dir);
        o->stage[0] = '\0';
        return diag_set(d, EXIT_SYSTEM, dir, 0, 0, "cannot write into the output directory: %s",
                        strerror(e));
    }
    return 0;
}

/* The staged path of file name into buf; records the name for out_finish. */
static const char *out_path(struct design_out *o, const char *name, char *buf, size_t n)
{
    if (o->nfile < DESIGN_MAX_FILES)
        snprintf(o->file[o->nfile++], sizeof o->file[0], "%s", name);
    snprintf(buf, n, "%s/%s", o->stage, name);
    return buf;
}

/* Remove the staging directory and whatever is in it (and dir when this run made it). */
static void out_cancel(struct design_out *o)
{
    DIR *dp;
    struct dirent *e;
    char p[2400];

    if (o->stage[0] == '\0')
        return;
    dp = opendir(o->stage);
    if (dp != NULL) {
        while ((e = readdir(dp)) != NULL) {
            if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
                continue;
            snprintf(p, sizeof p, "%s/%s", o->stage, e->d_name);
            unlink(p);
        }
        closedir(dp);
    }
    rmdir(o->stage);
    o->stage[0] = '\0';
    if (o->made_dir)
        rmdir(o->dir);
}

/* Move every staged file into dir; 0, or -1 with d set. */
static int out_finish(struct design_out *o, struct diag *d)
{
    char from[2400], to[2400];
    int i;

    for (i = 0; i < o->nfile; i++) {
        snprintf(from, sizeof from, "%s/%s", o->stage, o->file[i]);
        snprintf(to, sizeof to, "%s/%s", o->dir, o->file[i]);
        if (access(from, F_OK) != 0)
            continue; /* a step that wrote nothing */
        if (rename(from, to) != 0)
            return diag_set(d, EXIT_SYSTEM, to, 0, 0, "cannot write: %s", strerror(errno));
    }
    rmdir(o->stage);
    o->stage[0] = '\0';
    return 0;
}

/* Run another command with arguments args (NULL-terminated); returns its exit status. */
static int run_command(const char *name, const char **args)
{
    const struct cmd_entry *e = cmd_find(name);
    char *argv[16];
    int argc = 0, rc;

    if (e == NULL)
        return EXIT_SYSTEM;
    argv[argc++] = (char *)name;
    while (*args && argc < 15)
        argv[argc++] = (char *)*args++;
    argv[argc] = NULL;
    rc = e->run(argc, argv);
    fflush(stdout);
    return rc;
}

/* Print the short summary of the run. */
static void summary(const struct report_data *rd, const struct design_out *o)
{
    const struct scale_result *r = rd->size;
    const struct scale_candidate *c = &r->cand[rd->cand];
    const struct scale_chain *ch = &c->chain[rd->chain];
    int i;

    printf("design:      %s\n", rd->des->name && rd->des->name[0] ? rd->des->name : rd->des->path);
    printf("section:     MD %.1f to %.1f m (%.1f m), factor %.1f to a %.2f m bent pipe\n",
           rd->des->section_from, rd->des->section_to, r->section_length, r->factor, r->lab_length);
    printf("recommended: %s field pipe, %s chain%s\n", c->pipe.name, r->chain_pipe[rd->chain].name,
           rd->recommended ? "" : " (FAILS a check)");
    printf("lab:         %d blocks of %.3f m (%.2f kg), %d springs of %.0f N/m,\n", ch->blocks,
           ch->block_length, ch->block_mass, ch->springs, ch->spring_stiffness);
    printf("             counterweight %.1f kg, lab stiffness %.0f N/m, forces %.0f / %.0f N\n",
           c->lab.counterweight, c->lab.stiffness, c->lab.f.upper, c->lab.f.lower);
    printf("trip:        %.4f m at %.5f m/s\n", r->trip_distance, r->trip_velocity);
    printf("checks:      %d of %zu pairs pass\n", rd->check->npass, rd->check->npair);
    for (i = 0; i < o->nfile; i++)
        printf("%s %s/%s\n", i == 0 ? "wrote:      " : "            ", o->dir, o->file[i]);
}

/* Load, run every step into the staging directory, and move the results into place. */
static int run(int argc, char **argv)
{
    struct cmd_render ctx = {&cmd_design_entry, DRAG_SOFT_STRING, -1};
    struct cmd_opts o;
    struct design *des;
    struct report_data rd;
    struct layout_input li;
    struct design_out out;
    struct diag d;
    struct timespec t0;
    char dir[2048], p[2400];
    const char *model;
    int status, first, rc, check_rc = EXIT_OK;

    first = cmd_parse(&cmd_design_entry, argc, argv, cmd_render_longopts, cmd_render_opt, &ctx, &o,
                      &status);
    if (first < 0)
        return status;
    model = drag_model_name(ctx.model);
    diag_clear(&d);
    clock_gettime(CLOCK_MONOTONIC, &t0);
    des = design_load(argv[first], &d);
    if (des == NULL)
        return cmd_fail(&d);
    if (o.output != NULL)
        snprintf(dir, sizeof dir, "%s", o.output);
    else
        default_dir(argv[first], dir, sizeof dir);
    if (report_collect(des, ctx.model, &rd, &d) < 0) {
        design_free(des);
        return cmd_fail(&d);
    }
    progress("sizing and checks", &t0);
    clock_gettime(CLOCK_MONOTONIC, &t0);
    if (ctx.circulation >= 0)
        rd.circulation = ctx.circulation;
    if (report_simulate(&rd, &d) < 0 || report_compare(&rd, &d) < 0) {
        rc = cmd_fail(&d);
        goto done;
    }
    progress("simulation", &t0);
    if (out_begin(&out, dir, &d) < 0) {
        rc = cmd_fail(&d);
        goto done;
    }

    /* The tables, written by the commands that own them. */
    clock_gettime(CLOCK_MONOTONIC, &t0);
    {
        const char *size_args[] = {argv[first],
                                   "--model",
                                   model,
                                   "--format",
                                   "csv",
                                   "-o",
                                   out_path(&out, "size.csv", p, sizeof p),
                                   NULL};
        if ((rc = run_command("size", size_args)) != EXIT_OK)
            goto fail;
    }
    {
        const char *drag_args[] = {argv[first],
                                   "--model",
                                   model,
                                   "--format",
                                   "csv",
                                   "-o",
                                   out_path(&out, "drag.csv", p, sizeof p),
                                   NULL};
        if ((rc = run_command("drag", drag_args)) != EXIT_OK)
            goto fail;
    }
    {
        const char *check_args[] = {
            argv[first], "--model", model, "-o", out_path(&out, "check.txt", p, sizeof p), NULL};
        check_rc = run_command("check", check_args);
        if (check_rc != EXIT_OK && check_rc != EXIT_CHECK_FAILED) {
            rc = check_rc;
            goto fail;
        }
    }
    if (des->sim != NULL) {
        const char *sim_args[] = {
            argv[first], "--format", "csv", "-o", out_path(&out, "hkl.csv", p, sizeof p), NULL};
        if ((rc = run_command("simulate", sim_args)) != EXIT_OK)
            goto fail;
    }

    /* The two documents. */
    clock_gettime(CLOCK_MONOTONIC, &t0);
    if (report_write(out_path(&out, "report.pdf", p, sizeof p), &rd, &d) < 0)
        goto fail_diag;
    report_layout(&rd, &li);
    if (layout_write(out_path(&out, "layout.pdf", p, sizeof p), &li, &d) < 0)
        goto fail_diag;
    progress("drawing", &t0);
    if (out_finish(&out, &d) < 0)
        goto fail_diag;
    summary(&rd, &out);
    rc = check_rc;
    goto done;

fail_diag:
    rc = cmd_fail(&d);
fail:
    out_cancel(&out);
done:
    report_data_free(&rd);
    design_free(des);
    return rc;
}

const struct cmd_entry cmd_design_entry = {
    .name = "design",
    .summary = "run everything for a design: report, layout, tables, checks",
    .usage = "DESIGN",
    .help = "  -o DIR              output directory (default ./DESIGNNAME-out/)\n"
            "  --model M           drag model for the sizing: chord, soft-string (default),\n"
            "                      discrete\n"
            "  --circulation       draw the parts for future circulation tests in the\n"
            "                      layout and the report (default: lab.circulation)\n"
            "  --no-circulation    leave them out even when the design asks for them\n"
            "Writes report.pdf, layout.pdf, size.csv, drag.csv, check.txt and, when the\n"
            "design has a simulation block, hkl.csv.  Exit status as `bendrig check`.\n",
    .min_args = 1,
    .max_args = 1,
    .run = run,
};
