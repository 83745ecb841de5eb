/*
 * bendrig drag: static tension and side (normal) force of the field string
 * tripping through a design's well, for every candidate pipe (or one pipe,
 * or the design's own string), by one model (chord = the thesis
 * spreadsheet, soft-string = the correct physics, discrete = thesis eqs.
 * 59/63), or all three side by side with their differences (--compare,
 * the way thesis Table 5 does).  Prints a summary per pipe: tension at the
 * section's lower and upper ends, total normal force in the section and the
 * hookload at the section top; JSON and --stations add every station.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "angle.h"
#include "cmd.h"
#include "design.h"
#include "drag.h"
#include "job.h"
#include "planar.h"
#include "trajectory.h"
#include "units.h"

/* Most segments --segments accepts. */
#define DRAG_MAX_SEGMENTS 1000000

extern const struct cmd_entry cmd_drag_entry;

enum { OPT_MODEL = CMD_OPT_BASE, OPT_OP, OPT_PIPE, OPT_COMPARE, OPT_SEGMENTS, OPT_STRING,
       OPT_STATIONS, OPT_PLANE };

struct drag_args {
    enum drag_model model;
    enum drag_op op;
    const char *pipe; /* --pipe ID, NULL = the candidates */
    int compare, segments, string, stations, plane;
};

/* Handle the command's own options. */
static int on_opt(int key, const char *arg, void *ctx)
{
    struct drag_args *a = ctx;
    long n;

    switch (key) {
    case OPT_MODEL:
        return cmd_model_arg(&cmd_drag_entry, arg, &a->model);
    case OPT_OP:
        if (drag_op_parse(arg, &a->op) == 0)
            return 0;
        cmd_usage_error(&cmd_drag_entry, "--op must be out, in or static, got '%s'", arg);
        return -1;
    case OPT_PIPE:
        a->pipe = arg;
        return 0;
    case OPT_COMPARE:
        a->compare = 1;
        return 0;
    case OPT_SEGMENTS:
        if (cmd_int_arg(&cmd_drag_entry, "--segments", arg, 1, DRAG_MAX_SEGMENTS, &n) != 0)
            return -1;
        a->segments = (int)n;
        return 0;
    case OPT_STRING:
        a->string = 1;
        return 0;
    case OPT_STATIONS:
        a->stations = 1;
        return 0;
    case OPT_PLANE:
        a->plane = 1;
        return 0;
    }
    return -1;
}

/* One computed case: a pipe (or the string) through the well by one model. */
struct result {
    const char *name;
    enum drag_model model;
    struct drag_path *path;
    struct drag_station *st;
    struct drag_summary sum;
};

/* Run model m for pipe (NULL = the design's string); 0 or -1 with d set. */
static int compute(const struct design *des, const struct pipe *pipe, enum drag_model m,
                   const struct drag_args *a, struct result *r, struct diag *d)
{
    memset(r, 0, sizeof *r);
    r->name = pipe ? pipe->name : "string";
    r->model = m;
    r->path = drag_path_design(des, pipe, m, a->segments, d);
    if (r->path == NULL)
        return -1;
    if (a->plane)
        r->path->azi = NULL;
    r->st = calloc(r->path->n, sizeof *r->st);
    if (r->st == NULL)
        return diag_set(d, EXIT_SYSTEM, NULL, 0, 0, "out of memory");
    if (drag_run(m, a->op, r->path, r->st, d) < 0) {
        if (d->file[0] == '\0' && strlen(des->path) < sizeof d->file)
            memcpy(d->file, des->path, strlen(des->path) + 1);
        return -1;
    }
    drag_summarize(r->path, r->st, des->section_from, des->section_to, &r->sum);
    return 0;
}

/* Release one result. */
static void result_free(struct result *r)
{
    drag_path_free(r->path);
    free(r->st);
    r->path = NULL;
    r->st = NULL;
}

/* JSON object of one result (SI; inclination in degrees, as `flatten`). */
static void json_result(struct json *j, const struct result *r, int stations)
{
    size_t i;

    json_obj_begin(j);
    json_kv_str(j, "pipe", r->name);
    json_kv_num(j, "lower", r->sum.lower);
    json_kv_num(j, "upper", r->sum.upper);
    json_kv_num(j, "normal", r->sum.normal);
    json_kv_num(j, "hookload", r->sum.hookload);
    if (stations) {
        json_key(j, "stations");
        json_arr_begin(j);
        for (i = 0; i < r->path->n; i++) {
            const struct drag_station *s = &r->st[i];
            json_obj_begin(j);
            json_kv_num(j, "md", s->md);
            json_kv_num(j, "inc", s->inc * ANGLE_DEG_PER_RAD);
            json_kv_num(j, "tension", s->tension);
            json_kv_num(j, "normal", s->normal);
            json_kv_num(j, "normal_rate", s->normal_rate);
            json_kv_str(j, "side", s->side < 0 ? "high" : s->side > 0 ? "low" : "none");
            json_obj_end(j);
        }
        json_arr_end(j);
    }
    json_obj_end(j);
}

/* Per-station table of n results: one table per pipe, or one CSV with a Pipe column. */
static int print_stations(FILE *fp, const struct result *r, int n, enum out_format f,
                          enum unit_system u)
{
    const char *lu = units_name(UNIT_LENGTH, u), *fu = units_name(UNIT_FORCE, u);
    int csv = f == OUT_CSV, c0 = csv ? 1 : 0, k, rc = 0;
    struct table *t = NULL;
    size_t i;

    for (k = 0; rc == 0 && k < n; k++) {
        if (t == NULL) {
            if ((t = table_alloc(6 + c0)) == NULL)
                return -1;
            if (csv)
                table_column(t, 0, "Pipe", NULL, 0);
            table_column(t, c0 + 0, "MD", lu, 2);
            table_column(t, c0 + 1, "Inc", "deg", 2);
            table_column(t, c0 + 2, "Tension", fu, 0);
            table_column(t, c0 + 3, "Normal", fu, 0);
            table_column(t, c0 + 4, "Normal/len", units_name(UNIT_FORCE_PER_LENGTH, u), 2);
            table_column(t, c0 + 5, "Side", NULL, 0);
        }
        for (i = 0; i < r[k].path->n; i++) {
            const struct drag_station *s = &r[k].st[i];
            if (csv)
                table_str(t, r[k].name);
            table_num(t, units_display(s->md, UNIT_LENGTH, u));
            table_num(t, s->inc * ANGLE_DEG_PER_RAD);
            table_num(t, units_display(s->tension, UNIT_FORCE, u));
            table_num(t, units_display(s->normal, UNIT_FORCE, u));
            table_num(t, units_display(s->normal_rate, UNIT_FORCE_PER_LENGTH, u));
            table_str(t, i + 1 == r[k].path->n ? ""
                         : s->side < 0         ? "high"
                         : s->side > 0         ? "low"
                                               : "none");
        }
        if (!csv) {
            fprintf(fp, "\n# %s, %s, stations (normal: the interval below each station)\n",
                    r[k].name, drag_model_name(r[k].model));
            rc = table_print(t, fp, f);
            table_free(t);
            t = NULL;
        }
    }
    if (t != NULL) {
        rc = table_print(t, fp, f);
        table_free(t);
    }
    return rc;
}

/* What the flattening the design's rig is built on costs (issue 21). */
struct drag_planar {
    struct profile *prof;
    struct planar_forces f;
};

/* The '#' line on what the planar rig loses, from the field string's forces. */
static void print_planar(FILE *fp, const struct design *des, const struct drag_planar *pl,
                         enum unit_system u)
{
    const struct profile *p = pl->prof;
    const char *fu = units_name(UNIT_FORCE, u), *lu = units_name(UNIT_LENGTH, u);

    fprintf(fp,
            "# planar rig (%s profile): the 3D section turns %.2f deg of dogleg, the profile "
            "%.2f deg, and lies up to %.2f %s off its best vertical plane; %s pulling out "
            "(soft-string) at the section top: 3D %.0f %s, 2D profile %.0f %s (%+.2f %%)\n",
            flatten_method_name(p->method), p->dogleg_total * ANGLE_DEG_PER_RAD,
            p->inc_travel * ANGLE_DEG_PER_RAD, units_display(p->lateral_max, UNIT_LENGTH, u), lu,
            des->string[0].pipe.name, units_display(pl->f.force_3d, UNIT_FORCE, u), fu,
            units_display(pl->f.force_2d, UNIT_FORCE, u), fu, 100 * pl->f.gap);
}

/* Summary table of n results of one model; pl (may be NULL) adds the planar line. */
static int print_summary(FILE *fp, const struct design *des, const struct result *r, int n,
                         const struct drag_args *a, const struct drag_planar *pl,
                         enum out_format f, enum unit_system u)
{
    const char *fu = units_name(UNIT_FORCE, u), *lu = units_name(UNIT_LENGTH, u);
    struct table *t = table_alloc(5);
    int i, rc;

    if (t == NULL)
        return -1;
    if (a->stations && f == OUT_CSV) {
        /* CSV: one table only, the stations */
        table_free(t);
        return print_stations(fp, r, n, f, u);
    }
    table_column(t, 0, "Pipe", NULL, 0);
    table_column(t, 1, "Lower", fu, 0);
    table_column(t, 2, "Upper", fu, 0);
    table_column(t, 3, "Normal", fu, 0);
    table_column(t, 4, "Hookload", fu, 0);
    for (i = 0; i < n; i++) {
        table_str(t, r[i].name);
        table_num(t, units_display(r[i].sum.lower, UNIT_FORCE, u));
        table_num(t, units_display(r[i].sum.upper, UNIT_FORCE, u));
        table_num(t, units_display(r[i].sum.normal, UNIT_FORCE, u));
        table_num(t, units_display(r[i].sum.hookload, UNIT_FORCE, u));
    }
    if (f == OUT_TABLE)
        fprintf(fp,
                "# %s: model %s, op %s; section MD %.1f to %.1f %s; lower/upper = tension at "
                "its ends, normal < 0 = high side\n",
                des->path, drag_model_name(a->model), drag_op_name(a->op),
                units_display(des->section_from, UNIT_LENGTH, u),
                units_display(des->section_to, UNIT_LENGTH, u), lu);
    if (f == OUT_TABLE && pl != NULL)
        print_planar(fp, des, pl, u);
    rc = table_print(t, fp, f);
    table_free(t);
    if (rc == 0 && a->stations)
        rc = print_stations(fp, r, n, f, u);
    return rc;
}

int drag_write(FILE *fp, const struct design *des, const struct job_drag *jd, enum out_format f,
               enum unit_system u)
{
    struct drag_args a = {jd->model, DRAG_OUT, NULL, 0, 0, 0, 0, 0};
    struct result r[SCALE_MAX_PIPES];
    int i, n = des->ncandidates < SCALE_MAX_PIPES ? des->ncandidates : SCALE_MAX_PIPES;

    memset(r, 0, sizeof r);
    for (i = 0; i < n; i++) {
        r[i].name = des->candidates[i].name;
        r[i].model = jd->model;
        r[i].sum = jd->sum[i];
    }
    return print_summary(fp, des, r, n, &a, NULL, f, u);
}

/* Relative difference of x from the reference, in percent. */
static double pct(double x, double ref)
{
    return ref != 0 ? 100 * (x - ref) / fabs(ref) : NAN;
}

/* --compare: every model for each pipe, with differences from the chord (Table 5 style). */
static int print_compare(FILE *fp, const struct design *des, const struct result (*r)[3], int n,
                         const struct drag_args *a, enum out_format f, enum unit_system u)
{
    static const char *const qname[] = {"upper", "lower", "normal"};
    const char *fu = units_name(UNIT_FORCE, u);
    struct table *t = table_alloc(7);
    int i, q, rc;

    if (t == NULL)
        return -1;
    table_column(t, 0, "Pipe", NULL, 0);
    table_column(t, 1, "Force", NULL, 0);
    table_column(t, 2, "Chord", fu, 0);
    table_column(t, 3, "Soft-string", fu, 0);
    table_column(t, 4, "vs chord", "%", 2);
    table_column(t, 5, "Discrete", fu, 0);
    table_column(t, 6, "vs chord", "%", 2);
    for (i = 0; i < n; i++) {
        for (q = 0; q < 3; q++) {
            double v[3];
            int m;
            for (m = 0; m < 3; m++)
                v[m] = q == 0 ? r[i][m].sum.upper : q == 1 ? r[i][m].sum.lower : r[i][m].sum.normal;
            table_str(t, r[i][0].name);
            table_str(t, qname[q]);
            table_num(t, units_display(v[DRAG_CHORD], UNIT_FORCE, u));
            table_num(t, units_display(v[DRAG_SOFT_STRING], UNIT_FORCE, u));
            table_num(t, pct(v[DRAG_SOFT_STRING], v[DRAG_CHORD]));
            table_num(t, units_display(v[DRAG_DISCRETE], UNIT_FORCE, u));
            table_num(t, pct(v[DRAG_DISCRETE], v[DRAG_CHORD]));
        }
    }
    if (f == OUT_TABLE)
        fprintf(fp,
                "# %s: op %s; chord = thesis spreadsheet (no capstan friction), soft-string = "
                "correct physics, discrete = eqs. (59)/(63) per %s\n",
                des->path, drag_op_name(a->op),
                a->segments > 0 ? "equal segment" : "survey interval");
    rc = table_print(t, fp, f);
    table_free(t);
    return rc;
}

/* JSON of --compare. */
static void json_compare(FILE *fp, const struct result (*r)[3], int n, const struct drag_args *a)
{
    struct json j;
    int i, m;

    json_init(&j, fp);
    json_obj_begin(&j);
    json_kv_str(&j, "op", drag_op_name(a->op));
    json_key(&j, "pipes");
    json_arr_begin(&j);
    for (i = 0; i < n; i++) {
        json_obj_begin(&j);
        json_kv_str(&j, "pipe", r[i][0].name);
        for (m = 0; m < 3; m++) {
            json_key(&j, drag_model_name((enum drag_model)m));
            json_obj_begin(&j);
            json_kv_num(&j, "lower", r[i][m].sum.lower);
            json_kv_num(&j, "upper", r[i][m].sum.upper);
            json_kv_num(&j, "normal", r[i][m].sum.normal);
            json_kv_num(&j, "hookload", r[i][m].sum.hookload);
            json_obj_end(&j);
        }
        json_obj_end(&j);
    }
    json_arr_end(&j);
    json_obj_end(&j);
}

/* The defaults of the command's options (copied into its context before parsing). */
static const struct drag_args drag_default = {DRAG_SOFT_STRING, DRAG_OUT, NULL, 0, 0, 0, 0, 0};

static const struct option drag_longopts[] = {
    {"model", required_argument, NULL, OPT_MODEL},
    {"op", required_argument, NULL, OPT_OP},
    {"pipe", required_argument, NULL, OPT_PIPE},
    {"compare", no_argument, NULL, OPT_COMPARE},
    {"segments", required_argument, NULL, OPT_SEGMENTS},
    {"string", no_argument, NULL, OPT_STRING},
    {"stations", no_argument, NULL, OPT_STATIONS},
    {"plane", no_argument, NULL, OPT_PLANE},
    {NULL, 0, NULL, 0},
};

/* The pipes to compute: --string, --pipe ID, or the candidates. */
static int choose_pipes(const struct design *des, const struct drag_args *a,
                        const struct pipe **list, int *n, struct diag *d)
{
    char sugg[512];
    int i;

    if (a->string) {
        list[0] = NULL;
        *n = 1;
        return 0;
    }
    if (a->pipe == NULL) {
        for (i = 0; i < des->ncandidates; i++)
            list[i] = &des->candidates[i];
        *n = des->ncandidates;
        return 0;
    }
    for (i = 0; i < des->ncandidates; i++)
        if (strcmp(des->candidates[i].name, a->pipe) == 0) {
            list[0] = &des->candidates[i];
            *n = 1;
            return 0;
        }
    list[0] = catalog_find(des->catalog, a->pipe);
    if (list[0] != NULL) {
        *n = 1;
        return 0;
    }
    if (catalog_suggest(des->catalog, a->pipe, 3, sugg, sizeof sugg) > 0)
        return diag_set(d, EXIT_BAD_INPUT, NULL, 0, 0,
                        "--pipe: unknown pipe '%s' in catalog '%s' (did you mean %s?)", a->pipe,
                        des->catalog_name, sugg);
    return diag_set(d, EXIT_BAD_INPUT, NULL, 0, 0, "--pipe: unknown pipe '%s' in catalog '%s'",
                    a->pipe, des->catalog_name);
}

static int run(const struct cmd_call *call)
{
    struct drag_args a = *(const struct drag_args *)call->ctx;
    const struct cmd_opts o = call->opts;
    struct diag d;
    struct out out;
    struct design *des;
    const struct pipe *list[DESIGN_MAX_LIST];
    struct result (*res)[3] = NULL;
    int n = 0, i, m, rc = -1, finished = 0;

    if (a.string && a.pipe != NULL)
        return cmd_usage_error(&cmd_drag_entry, "give --pipe or --string, not both");
    diag_clear(&d);
    des = design_load(call->args[0], &d);
    if (des == NULL)
        return cmd_fail(&d);
    if (choose_pipes(des, &a, list, &n, &d) < 0)
        goto done;
    res = n > 0 ? calloc((size_t)n, sizeof *res) : NULL;
    if (res == NULL) {
        diag_set(&d, EXIT_SYSTEM, NULL, 0, 0, "out of memory");
        goto done;
    }
    for (i = 0; i < n; i++)
        for (m = 0; m < 3; m++)
            if ((a.compare || m == (int)a.model) && compute(des, list[i], m, &a, &res[i][m], &d) < 0)
                goto done;
    if (out_open(&out, o.output, &d) != 0)
        goto done;
    if (a.compare && o.format == OUT_JSON) {
        json_compare(out.fp, res, n, &a);
        rc = 0;
    } else if (a.compare) {
        rc = print_compare(out.fp, des, res, n, &a, o.format, o.units);
    } else if (o.format == OUT_JSON) {
        struct json j;
        json_init(&j, out.fp);
        json_obj_begin(&j);
        json_kv_str(&j, "model", drag_model_name(a.model));
        json_kv_str(&j, "op", drag_op_name(a.op));
        json_key(&j, "pipes");
        json_arr_begin(&j);
        for (i = 0; i < n; i++)
            json_result(&j, &res[i][a.model], 1);
        json_arr_end(&j);
        json_obj_end(&j);
        rc = 0;
    } else {
        struct result *one = calloc((size_t)n, sizeof *one);
        struct drag_planar pl = {NULL, {NAN, NAN, NAN, NAN}};
        if (o.format == OUT_TABLE) {
            pl.prof = profile_flatten(des->traj, des->survey, des->section_from, des->section_to,
                                      des->flatten, &d);
            if (pl.prof == NULL || planar_forces(des, NULL, pl.prof, &pl.f, &d) != 0) {
                profile_free(pl.prof);
                free(one);
                out_abort(&out);
                goto done;
            }
        }
        if (one != NULL) {
            for (i = 0; i < n; i++)
                one[i] = res[i][a.model];
            rc = print_summary(out.fp, des, one, n, &a, pl.prof ? &pl : NULL, o.format,
                               o.units);
            free(one);
        }
        profile_free(pl.prof);
    }
    rc = cmd_out_finish(&out, rc, o.output ? o.output : "stdout", "write error", &d);
    finished = 1;
done:
    for (i = 0; res != NULL && i < n; i++)
        for (m = 0; m < 3; m++)
            result_free(&res[i][m]);
    free(res);
    design_free(des);
    return finished ? rc : cmd_fail(&d);
}

const struct cmd_entry cmd_drag_entry = {
    .name = "drag",
    .summary = "static tension and side force through the section, per candidate pipe",
    .usage = "[--model chord|soft-string|discrete] [--op out|in|static] [--pipe ID] "
             "[--compare] DESIGN",
    .help = "options:\n"
            "  --model M      soft-string (default): dT/ds = w cos a +/- mu |N| with the\n"
            "                 tension-curvature term, 3D (Johancsik); chord: the thesis\n"
            "                 spreadsheet, eq. (31) per straight section and over the whole\n"
            "                 section at its mean inclination (no capstan friction);\n"
            "                 discrete: thesis eqs. (59)/(63) per survey interval\n"
            "  --op OP        out (pulling out, default), in (running in), static (mu = 0)\n"
            "  --pipe ID      one pipe (a candidate or any catalog id) instead of\n"
            "                 field.candidates\n"
            "  --string       the design's field.string (may mix pipes) instead\n"
            "  --compare      all three models side by side with their differences\n"
            "  --segments N   split the section into N equal segments (any model)\n"
            "  --plane        ignore azimuth: a 2D well in the vertical plane\n"
            "  --stations     also print every station (JSON always has them; with\n"
            "                 --format csv, only the stations, with a Pipe column)\n",
    .min_args = 1,
    .max_args = 1,
    .longopts = drag_longopts,
    .opt = on_opt,
    .ctx_size = sizeof(struct drag_args),
    .ctx_default = &drag_default,
    .common = CMD_COMMON_ALL,
    .format = OUT_TABLE,
    .run = run,
};
