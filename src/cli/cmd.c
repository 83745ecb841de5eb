/* The command table and the option parsing every command shares. */
#include "cmd.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "asbuilt.h"
#include "bend.h"
#include "chain.h"
#include "design.h"
#include "job.h"
#include "mcstudy.h"
#include "prov.h"
#include "survey.h"
#include "survey-read.h"
#include "yamldoc.h"

extern const struct cmd_entry cmd_survey_entry, cmd_flatten_entry, cmd_catalog_entry,
    cmd_drag_entry, cmd_size_entry, cmd_check_entry, cmd_simulate_entry, cmd_fit_entry,
    cmd_layout_entry, cmd_report_entry, cmd_design_entry, cmd_bench_entry, cmd_verify_entry,
    cmd_broomstick_entry;
extern const struct cmd_entry cmd_sweep_entry, cmd_init_entry, cmd_log_entry, cmd_bend_entry;

const struct cmd_entry *const cmd_table[] = {
    &cmd_init_entry,
    &cmd_design_entry,
    &cmd_survey_entry,
    &cmd_flatten_entry,
    &cmd_catalog_entry,
    &cmd_drag_entry,
    &cmd_broomstick_entry,
    &cmd_size_entry,
    &cmd_check_entry,
    &cmd_bend_entry,
    &cmd_simulate_entry,
    &cmd_verify_entry,
    &cmd_fit_entry,
    &cmd_log_entry,
    &cmd_layout_entry,
    &cmd_report_entry,
    &cmd_bench_entry,
    &cmd_sweep_entry,
    NULL,
};

const struct cmd_entry *cmd_find(const char *name)
{
    int i;

    for (i = 0; cmd_table[i] != NULL; i++)
        if (strcmp(cmd_table[i]->name, name) == 0)
            return cmd_table[i];
    return NULL;
}

const char *cmd_nearest(const char *name)
{
    const char *best = NULL;
    int i, bestd = 3;

    for (i = 0; cmd_table[i] != NULL; i++) {
        int d = yamldoc_edit_distance(name, cmd_table[i]->name);
        if (strncmp(name, cmd_table[i]->name, strlen(name)) == 0 && strlen(name) >= 2)
            d = 1;
        if (d < bestd) {
            bestd = d;
            best = cmd_table[i]->name;
        }
    }
    return best;
}

void cmd_help(const struct cmd_entry *e, FILE *fp)
{
    static const char *const fmt_name[] = {"table", "csv", "json"};

    fprintf(fp, "usage: bendrig %s %s\n\n%s\n", e->name, e->usage, e->summary);
    if (e->help != NULL && e->help[0] != '\0')
        fprintf(fp, "\n%s", e->help);
    fputs("\ncommon options:\n", fp);
    if (e->common & CMD_FORMAT)
        fprintf(fp, "  --format table|csv|json  how to print results (default %s)\n",
                fmt_name[e->format]);
    if (e->common & CMD_UNITS)
        fputs("  --units si|field         units of printed tables (default si)\n", fp);
    if (e->common & CMD_OUTPUT)
        fputs("  -o FILE                  write results to FILE (atomically)\n", fp);
    if (e->common & CMD_PAIR)
        fputs("  --pair FIELD,CHAIN       this (field pipe, chain pipe) pair instead of the\n"
              "                           recommended one, e.g. \"2-3/8 DP 4.85,3-1/2 DP 9.50\"\n",
              fp);
    if (e->common & CMD_BUDGET)
        fputs("  --budget N, --max-steps N  block-steps a simulation may cost, estimated before\n"
              "                           integrating (default 1e9; see bendrig(1) BUDGET)\n",
              fp);
    fputs("  -h, --help               show this help\n", fp);
}

int cmd_usage_error(const struct cmd_entry *e, const char *fmt, ...)
{
    va_list ap;

    fputs("bendrig: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\nusage: bendrig %s %s\n", e->name, e->usage);
    return EXIT_USAGE;
}

/* Put the call's --pair FIELD,CHAIN (checked by cmd_parse) into jo->pair, when given. */
static void cmd_pair_apply(const struct cmd_call *c, struct job_opts *jo)
{
    if (c->opts.pair != NULL)
        job_pair_parse(c->opts.pair, &jo->pair, NULL, 0);
}

int cmd_fail(const struct diag *d)
{
    diag_print(d, stderr);
    return d->status ? d->status : EXIT_BAD_INPUT;
}

int cmd_out_finish(struct out *o, int write_rc, const char *file, const char *msg, struct diag *d)
{
    if (write_rc != 0) {
        out_abort(o);
        diag_set(d, EXIT_SYSTEM, file, 0, 0, "%s", msg);
        return cmd_fail(d);
    }
    if (out_commit(o, d) != 0)
        return cmd_fail(d);
    return EXIT_OK;
}

void cmd_job_opts(const struct cmd_call *c, int full_design, struct job_opts *jo)
{
    job_opts_init(jo);
    jo->full_design = full_design;
    cmd_pair_apply(c, jo);
    jo->budget = c->opts.budget;
}

void cmd_render_job_opts(const struct cmd_call *c, int full_design, struct job_opts *jo)
{
    const struct cmd_render *r = c->ctx;

    cmd_job_opts(c, full_design, jo);
    jo->model = r->model;
    jo->circulation = r->circulation;
}

/* Load the call's design with jo into j and run steps; EXIT_OK, or the status after printing d. */
static int cmd_job_load(const struct cmd_call *c, const struct job_opts *jo, unsigned steps,
                        struct job *j, struct diag *d)
{
    unsigned job_steps = steps & ~CMD_STUDY;

    diag_clear(d);
    if (steps & CMD_STUDY)
        job_steps |= JOB_VERIFY;
    if (job_load(j, c->args[0], jo, d) < 0 || job_run(j, job_steps, d) < 0)
        return cmd_fail(d);
    if ((steps & CMD_STUDY) && j->des->survey != NULL && mcstudy_for_job(j, &j->mc, d) < 0)
        return cmd_fail(d);
    return EXIT_OK;
}

int cmd_write(const struct cmd_call *c, const struct job *j, cmd_write_fn fn, const void *arg,
              const char *file, const char *msg, struct diag *d)
{
    struct out out;

    if (out_open(&out, c->opts.output, d) != 0)
        return cmd_fail(d);
    return cmd_out_finish(&out, fn(out.fp, c, j, arg), file, msg, d);
}

/* Say on stderr that the job's rig has the bent pipe as built (lab.as_built), not as designed,
   and warn when it is not as long as designed. */
static void note_as_built(const struct cmd_call *c, const struct job *j)
{
    const struct asbuilt *a = j->des != NULL ? j->des->as_built : NULL;
    double L;

    if (a == NULL || !(j->done & JOB_SIZE))
        return;
    fprintf(stderr,
            "bendrig: note: %s: the bent pipe as built (lab.as_built %s, %zu bends), not as "
            "designed\n",
            c->args[0], a->path, a->n);
    L = bend_asbuilt_length(a);
    if (fabs(L / j->des->lab_length - 1) > BEND_LENGTH_WARN)
        diag_warn(a->path, 0, 0, "the pipe as built is %.4f m long, lab.bent_pipe_length %.4f m",
                  L, j->des->lab_length);
}

int cmd_job_do(const struct cmd_call *c, const struct job_opts *jo, unsigned steps, cmd_job_fn fn,
               void *arg)
{
    struct job j;
    struct diag d;
    int status = cmd_job_load(c, jo, steps, &j, &d);

    if (status == EXIT_OK)
        note_as_built(c, &j);
    if (status == EXIT_OK)
        status = fn(c, &j, arg, &d);
    mcstudy_free(j.mc);
    j.mc = NULL;
    job_free(&j);
    return status;
}

int cmd_write_result(const struct cmd_call *c, const struct job *j, cmd_write_fn fn,
                     const void *arg, struct diag *d)
{
    prov_design(j->des);
    return cmd_write(c, j, fn, arg, "", "cannot write the results", d);
}

/* cmd_job_run's step after the load: arg is the command's writer. */
static int write_result(const struct cmd_call *c, struct job *j, void *arg, struct diag *d)
{
    const cmd_write_fn *fn = arg;

    return cmd_write_result(c, j, *fn, NULL, d);
}

int cmd_job_run(const struct cmd_call *c, const struct job_opts *jo, unsigned steps,
                cmd_write_fn fn)
{
    return cmd_job_do(c, jo, steps, write_result, &fn);
}

int cmd_range_arg(const struct cmd_entry *e, const char *name, const char *arg, enum unit_kind k,
                  double lo, double hi, unsigned flags, double *v)
{
    char err[512];
    double x;

    if (units_parse(arg, k, &x, err, sizeof err, NULL) != 0) {
        cmd_usage_error(e, "%s: %s", name, err);
        return -1;
    }
    if (units_check_range(x, arg, k, lo, hi, flags, NULL, err, sizeof err) != 0) {
        cmd_usage_error(e, "%s %s", name, err);
        return -1;
    }
    *v = x;
    return 0;
}

int cmd_quantity_arg(const struct cmd_entry *e, const char *name, const char *arg, enum unit_kind k,
                     int positive, double *v)
{
    return cmd_range_arg(e, name, arg, k, positive ? 0 : -HUGE_VAL, HUGE_VAL,
                         positive ? UNITS_OPEN_LO : 0, v);
}

int cmd_int_arg(const struct cmd_entry *e, const char *name, const char *arg, long min, long max,
                long *v)
{
    char err[512];

    if (units_parse_int(arg, min, max, v, err, sizeof err) != 0) {
        cmd_usage_error(e, "%s %s", name, err);
        return -1;
    }
    return 0;
}

int cmd_model_arg(const struct cmd_entry *e, const char *arg, enum drag_model *m)
{
    if (drag_model_parse(arg, m) != 0) {
        cmd_usage_error(e, "--model must be chord, soft-string or discrete, got '%s'", arg);
        return -1;
    }
    return 0;
}

const struct option cmd_render_longopts[] = {
    CMD_RENDER_LONGOPTS,
    {NULL, 0, NULL, 0},
};

int cmd_render_opt(int key, const char *arg, void *ctx)
{
    struct cmd_render *c = ctx;

    if (key == CMD_RENDER_OPT)
        return cmd_model_arg(c->entry, arg, &c->model);
    if (key == CMD_RENDER_OPT + 1)
        c->circulation = 1;
    if (key == CMD_RENDER_OPT + 2)
        c->circulation = 0;
    return 0;
}

int cmd_stepper_arg(const struct cmd_entry *e, const char *arg, int *stepper)
{
    enum chain_stepper st;

    if (chain_stepper_parse(arg, &st) != 0) {
        cmd_usage_error(e,
                        "--stepper must be auto, implicit, rk8pd, rkf45, rkck, rk4 or msadams, "
                        "got '%s'",
                        arg);
        return -1;
    }
    *stepper = (int)st;
    return 0;
}

int cmd_md_unit_arg(const struct cmd_entry *e, const char *arg)
{
    double f;

    if (units_factor(UNIT_LENGTH, arg, &f) != 0) {
        cmd_usage_error(e, "--md-unit: unknown length unit '%s' (accepted: %s)", arg,
                        units_accepted(UNIT_LENGTH));
        return -1;
    }
    return 0;
}

struct survey *cmd_survey_load(const char *path, const char *md_unit, int *status)
{
    struct survey_opts so;

    memset(&so, 0, sizeof so);
    so.md_unit = md_unit;
    return cmd_survey_load_opts(path, &so, status);
}

int cmd_survey_opt(const struct cmd_entry *e, int key, const char *arg, struct survey_opts *so)
{
    char msg[256];

    switch (key - CMD_SURVEY_OPT) {
    case 0:
        if (survey_columns_check(arg, msg, sizeof msg) != 0) {
            cmd_usage_error(e, "--columns: %s", msg);
            return -1;
        }
        so->columns = arg;
        return 0;
    case 1:
        so->has_grid_convergence = 1;
        return cmd_range_arg(e, "--grid-convergence", arg, UNIT_ANGLE,
                             -SURVEY_MAX_GRID_CONVERGENCE, SURVEY_MAX_GRID_CONVERGENCE, 0,
                             &so->grid_convergence);
    case 2:
        so->trajectory = arg;
        return 0;
    }
    return -1;
}

struct survey *cmd_survey_load_opts(const char *path, const struct survey_opts *opt, int *status)
{
    struct survey_errlist *errs = calloc(1, sizeof *errs);
    struct survey_opts so = *opt;
    struct diag d;
    struct survey *s;
    size_t i;

    so.errors = errs;
    diag_clear(&d);
    s = survey_read(path, &so, &d);
    if (s == NULL) {
        if (errs != NULL && errs->n > 0) {
            for (i = 0; i < errs->n; i++)
                diag_print(&errs->e[i], stderr);
            if (errs->dropped > 0)
                fprintf(stderr, "bendrig: %s: %zu more errors not shown\n", path, errs->dropped);
        } else {
            diag_print(&d, stderr);
        }
        *status = d.status ? d.status : EXIT_BAD_INPUT;
    }
    free(errs);
    return s;
}

enum { OPT_FORMAT = 1, OPT_UNITS, OPT_SEED, OPT_PAIR, OPT_BUDGET, OPT_MAX_STEPS };

/* The common option of getopt key c as written on the command line, or NULL. */
static const char *common_name(int c, unsigned *bit)
{
    switch (c) {
    case OPT_FORMAT:
        *bit = CMD_FORMAT;
        return "--format";
    case OPT_UNITS:
        *bit = CMD_UNITS;
        return "--units";
    case 'o':
        *bit = CMD_OUTPUT;
        return "-o";
    case OPT_SEED:
        *bit = CMD_SEED;
        return "--seed";
    case OPT_PAIR:
        *bit = CMD_PAIR;
        return "--pair";
    case OPT_BUDGET:
    case OPT_MAX_STEPS:
        *bit = CMD_BUDGET;
        return c == OPT_BUDGET ? "--budget" : "--max-steps";
    }
    return NULL;
}

/* Handle one common option c (e honours it); 0, or -1 with *status set. */
static int common_opt(const struct cmd_entry *e, int c, const char *arg, struct cmd_opts *opts,
                      int *status)
{
    switch (c) {
    case 'o':
        opts->output = arg;
        return 0;
    case OPT_FORMAT:
        if (out_format_parse(arg, &opts->format) == 0)
            return 0;
        *status = cmd_usage_error(e, "--format must be table, csv or json, got '%s'", arg);
        return -1;
    case OPT_UNITS:
        if (out_units_parse(arg, &opts->units) == 0)
            return 0;
        *status = cmd_usage_error(e, "--units must be si or field, got '%s'", arg);
        return -1;
    case OPT_SEED:
        if (cmd_seed_arg(arg, &opts->seed) == 0)
            return 0;
        *status = EXIT_USAGE;
        return -1;
    case OPT_PAIR: {
        struct job_pair_sel sel;
        char why[128];
        if (job_pair_parse(arg, &sel, why, sizeof why) == 0) {
            opts->pair = arg;
            return 0;
        }
        *status = cmd_usage_error(e, "--pair %s, got '%s'", why, arg);
        return -1;
    }
    case OPT_BUDGET:
    case OPT_MAX_STEPS: /* block-steps (simcost.h): a count, so no unit */
        if (cmd_range_arg(e, c == OPT_BUDGET ? "--budget" : "--max-steps", arg, UNIT_NONE, 0,
                          HUGE_VAL, UNITS_OPEN_LO | UNITS_OPEN_HI, &opts->budget) == 0)
            return 0;
        *status = EXIT_USAGE;
        return -1;
    }
    return -1;
}

int cmd_seed_arg(const char *arg, unsigned long *seed)
{
    char origin[80], err[512];
    struct diag d;
    long v;

    /* the parser and the message of the design's seed key (yamldoc_int) */
    diag_clear(&d);
    snprintf(origin, sizeof origin, "--seed %.60s%s", arg, strlen(arg) > 60 ? "..." : "");
    if (strlen(arg) > 60) {
        diag_set(&d, EXIT_USAGE, origin, 0, 0, "seed must be a whole number up to %ld",
                 CMD_SEED_MAX);
    } else if (units_parse_int(arg, 0, CMD_SEED_MAX, &v, err, sizeof err) != 0) {
        diag_set(&d, EXIT_USAGE, origin, 0, 0, "seed %s", err);
    } else {
        *seed = (unsigned long)v;
        return 0;
    }
    diag_print(&d, stderr);
    return -1;
}

/* 1 when e's own options include --word (word ends at '='). */
static int has_option(const struct cmd_entry *e, const char *word)
{
    size_t n = strcspn(word, "=");
    int k;

    for (k = 0; e->longopts != NULL && e->longopts[k].name != NULL; k++)
        if (strlen(e->longopts[k].name) == n && strncmp(e->longopts[k].name, word, n) == 0)
            return 1;
    return 0;
}

/* The first command whose own options include --word when e's do not, or NULL. */
static const struct cmd_entry *owner_of(const struct cmd_entry *e, const char *word)
{
    int i;

    if (has_option(e, word))
        return NULL;
    for (i = 0; cmd_table[i] != NULL; i++)
        if (has_option(cmd_table[i], word))
            return cmd_table[i];
    return NULL;
}

/* Say why the option word w (unknown to e, or missing its argument) is refused. */
static int bad_option(const struct cmd_entry *e, int c, const char *w)
{
    const struct cmd_entry *other;

    /* optopt is a letter only for a short option; a long one is named as typed. */
    if (c == ':')
        return cmd_usage_error(e, "option '%s' needs an argument", w);
    if (optopt > ' ' && optopt < 127 && optopt != '?')
        return cmd_usage_error(e, "option -%c is unknown", optopt);
    if (strncmp(w, "--", 2) == 0 && (other = owner_of(e, w + 2)) != NULL)
        return cmd_usage_error(e, "%s does not take %.*s (an option of %s)", e->name,
                               (int)strcspn(w, "="), w, other->name);
    return cmd_usage_error(e, "option '%s' is unknown", w);
}

/* The getopt_long table of e: the common options, then e's own, {0}-terminated. */
static void option_table(const struct cmd_entry *e, struct option *all, size_t max)
{
    static const struct option common[] = {
        {"format", required_argument, NULL, OPT_FORMAT},
        {"units", required_argument, NULL, OPT_UNITS},
        {"output", required_argument, NULL, 'o'},
        {"seed", required_argument, NULL, OPT_SEED},
        {"pair", required_argument, NULL, OPT_PAIR},
        {"budget", required_argument, NULL, OPT_BUDGET},
        {"max-steps", required_argument, NULL, OPT_MAX_STEPS},
        {"help", no_argument, NULL, 'h'},
    };
    size_t n = 0, i;

    for (i = 0; i < sizeof common / sizeof common[0]; i++)
        if (!has_option(e, common[i].name)) /* a command's own --format wins */
            all[n++] = common[i];
    for (i = 0; e->longopts != NULL && e->longopts[i].name != NULL && n + 1 < max; i++)
        all[n++] = e->longopts[i];
    memset(&all[n], 0, sizeof all[n]);
}

/*
 * Parse argv (argv[0] is the command name) for command e into c: the
 * common options e honours (another common option is a usage error, exit
 * 2), --help, and e's own options (e->longopts, passed to e->opt with ctx,
 * which the caller set up from e->ctx_default).  Checks the positional count.
 * Returns 0, or -1 with the status in *status (EXIT_USAGE, or EXIT_OK
 * after --help).
 */
static int cmd_parse(const struct cmd_entry *e, int argc, char **argv, void *ctx,
                     struct cmd_call *call, int *status)
{
    struct option all[64];
    char shortopts[32];
    const char *name;
    unsigned bit;
    int c, npos;

    memset(call, 0, sizeof *call);
    call->entry = e;
    call->ctx = ctx;
    call->opts.format = e->format;
    option_table(e, all, sizeof all / sizeof all[0]);
    optind = 0; /* glibc: a full reset, so options may follow the arguments */
    opterr = 0;
    *status = EXIT_OK;
    /* A leading ':' makes a missing argument ':' rather than '?'. */
    snprintf(shortopts, sizeof shortopts, ":o:h%s", e->shortopts != NULL ? e->shortopts : "");
    while ((c = getopt_long(argc, argv, shortopts, all, NULL)) != -1) {
        if (c == 'h') {
            cmd_help(e, stdout);
            return -1;
        }
        if ((name = common_name(c, &bit)) != NULL) {
            if (!(e->common & bit)) {
                *status = cmd_usage_error(e, "%s does not take %s", e->name, name);
                return -1;
            }
            if (common_opt(e, c, optarg, &call->opts, status) < 0)
                return -1;
            call->given |= bit;
        } else if (c == '?' || c == ':') {
            *status = bad_option(e, c, argv[optind - 1]);
            return -1;
        } else if (e->opt == NULL || e->opt(c, optarg, ctx) != 0) {
            *status = EXIT_USAGE;
            return -1;
        }
    }
    npos = argc - optind;
    if (npos < e->nargs.min || (e->nargs.max >= 0 && npos > e->nargs.max)) {
        int many = e->nargs.max >= 0 && npos > e->nargs.max;
        int want = many ? e->nargs.max : e->nargs.min;
        *status = cmd_usage_error(e, "%s: expected %s%d argument%s, got %d", e->name,
                                  e->nargs.min == e->nargs.max ? "" : many ? "at most " : "at least ",
                                  want, want == 1 ? "" : "s", npos);
        return -1;
    }
    call->nargs = npos;
    call->args = argv + optind;
    return 0;
}

int cmd_dispatch(const struct cmd_entry *e, int argc, char **argv)
{
    struct cmd_call call;
    void *ctx = NULL;
    int status;

    if (e->ctx_size > 0 && (ctx = calloc(1, e->ctx_size)) == NULL) {
        fputs("bendrig: out of memory\n", stderr);
        return EXIT_SYSTEM;
    }
    if (e->ctx_default != NULL)
        memcpy(ctx, e->ctx_default, e->ctx_size);
    if (cmd_parse(e, argc, argv, ctx, &call, &status) == 0)
        status = e->run(&call);
    free(ctx);
    return status;
}
