/*
 * bendrig flatten: turn a section of a 3D survey into the 2D profile a lab
 * rig can build (MD, inclination, TVD, horizontal displacement, absolute and
 * relative to the section's first station), by one of three methods
 * (unroll, chord, vsec), report how far the section is from planar, and
 * optionally scale every length down to the lab (--scale / --lab-length).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cmd.h"
#include "survey.h"
#include "trajectory.h"
#include "units.h"

#define RAD2DEG (180.0 / 3.14159265358979323846)

extern const struct cmd_entry cmd_flatten_entry;

enum {
    OPT_MD_UNIT = CMD_OPT_BASE,
    OPT_VS_AZIMUTH,
    OPT_FROM,
    OPT_TO,
    OPT_METHOD,
    OPT_SCALE,
    OPT_LAB_LENGTH,
};

struct flatten_args {
    const char *md_unit;
    double vs_azimuth, from, to; /* rad, m, m; NaN = default */
    enum flatten_method method;
    double scale, lab_length; /* NaN = not given */
};

/* Handle the command's own options. */
static int on_opt(int key, const char *arg, void *ctx)
{
    struct flatten_args *a = ctx;

    switch (key) {
    case OPT_MD_UNIT:
        if (cmd_md_unit_arg(&cmd_flatten_entry, arg) != 0)
            return -1;
        a->md_unit = arg;
        return 0;
    case OPT_VS_AZIMUTH:
        return cmd_quantity_arg(&cmd_flatten_entry, "--vs-azimuth", arg, UNIT_ANGLE, 0,
                                &a->vs_azimuth);
    case OPT_FROM:
        return cmd_quantity_arg(&cmd_flatten_entry, "--from", arg, UNIT_LENGTH, 0, &a->from);
    case OPT_TO:
        return cmd_quantity_arg(&cmd_flatten_entry, "--to", arg, UNIT_LENGTH, 0, &a->to);
    case OPT_METHOD:
        if (flatten_method_parse(arg, &a->method) != 0) {
            cmd_usage_error(&cmd_flatten_entry, "--method must be unroll, chord or vsec, got '%s'",
                            arg);
            return -1;
        }
        return 0;
    case OPT_SCALE:
        return cmd_quantity_arg(&cmd_flatten_entry, "--scale", arg, UNIT_NONE, 1, &a->scale);
    case OPT_LAB_LENGTH:
        return cmd_quantity_arg(&cmd_flatten_entry, "--lab-length", arg, UNIT_LENGTH, 1,
                                &a->lab_length);
    }
    return -1;
}

/* Print the profile as JSON (lengths m, angles deg). */
static void print_json(FILE *fp, const struct profile *p)
{
    struct json j;
    double at, rmin = profile_min_radius(p, &at);
    size_t k;

    json_init(&j, fp);
    json_obj_begin(&j);
    json_kv_num(&j, "factor", p->factor);
    json_key(&j, "stations");
    json_arr_begin(&j);
    for (k = 0; k < p->n; k++) {
        json_obj_begin(&j);
        json_kv_num(&j, "md", p->md[k]);
        json_kv_num(&j, "tvd", p->tvd[k]);
        json_kv_num(&j, "horiz", p->horiz[k]);
        json_kv_num(&j, "lab_md", p->lab_md[k]);
        json_kv_num(&j, "lab_tvd", p->lab_tvd[k]);
        json_kv_num(&j, "lab_horiz", p->lab_horiz[k]);
        json_kv_num(&j, "inc", p->inc[k] * RAD2DEG);
        json_kv_num(&j, "rel_md", p->md[k] - p->md0);
        json_kv_num(&j, "rel_tvd", p->tvd[k] - p->tvd0);
        json_kv_num(&j, "rel_horiz", p->horiz[k] - p->horiz0);
        json_obj_end(&j);
    }
    json_arr_end(&j);
    json_kv_num(&j, "azimuth_change", p->azimuth_change * RAD2DEG);
    json_kv_num(&j, "net_azimuth_change", p->net_azimuth_change * RAD2DEG);
    json_kv_num(&j, "max_tvd_dev", p->max_tvd_dev);
    json_kv_num(&j, "max_tvd_dev_md", p->max_tvd_dev_md);
    json_kv_str(&j, "method", flatten_method_name(p->method));
    json_kv_str(&j, "tvd_source",
                p->method == FLATTEN_CHORD && p->tvd_from_file ? "file" : "minimum curvature");
    json_kv_num(&j, "from", p->md[0]);
    json_kv_num(&j, "to", p->md[p->n - 1]);
    json_kv_num(&j, "length", p->md[p->n - 1] - p->md0);
    json_kv_num(&j, "lab_length", (p->md[p->n - 1] - p->md0) / p->factor);
    json_kv_num(&j, "min_radius", rmin);
    json_kv_bool(&j, "from_interpolated", p->from_interp);
    json_kv_bool(&j, "to_interpolated", p->to_interp);
    json_obj_end(&j);
}

/* Print the profile as an aligned table or CSV, after '#' lines describing it. */
static int print_table(FILE *fp, const struct profile *p, const struct survey *s,
                       const struct flatten_args *a, enum out_format f, enum unit_system u)
{
    const char *lu = units_name(UNIT_LENGTH, u);
    int scaled = isfinite(a->scale) || isfinite(a->lab_length);
    int ncol = scaled ? 10 : 7, c = 0;
    struct table *t = table_alloc(ncol);
    double at, rmin = profile_min_radius(p, &at);
    size_t k;

    if (t == NULL)
        return -1;
    table_column(t, c++, "MD", lu, 2);
    table_column(t, c++, "Inc", "deg", 2);
    table_column(t, c++, "TVD", lu, 2);
    table_column(t, c++, "Horiz", lu, 2);
    table_column(t, c++, "dMD", lu, 2);
    table_column(t, c++, "dTVD", lu, 2);
    table_column(t, c++, "dHoriz", lu, 2);
    if (scaled) {
        table_column(t, c++, "Lab MD", lu, 3);
        table_column(t, c++, "Lab TVD", lu, 3);
        table_column(t, c++, "Lab Horiz", lu, 3);
    }
    for (k = 0; k < p->n; k++) {
        table_num(t, units_display(p->md[k], UNIT_LENGTH, u));
        table_num(t, p->inc[k] * RAD2DEG);
        table_num(t, units_display(p->tvd[k], UNIT_LENGTH, u));
        table_num(t, units_display(p->horiz[k], UNIT_LENGTH, u));
        table_num(t, units_display(p->md[k] - p->md0, UNIT_LENGTH, u));
        table_num(t, units_display(p->tvd[k] - p->tvd0, UNIT_LENGTH, u));
        table_num(t, units_display(p->horiz[k] - p->horiz0, UNIT_LENGTH, u));
        if (scaled) {
            table_num(t, units_display(p->lab_md[k], UNIT_LENGTH, u));
            table_num(t, units_display(p->lab_tvd[k], UNIT_LENGTH, u));
            table_num(t, units_display(p->lab_horiz[k], UNIT_LENGTH, u));
        }
    }
    fprintf(fp, "# %s: section MD %.2f to %.2f %s (%.2f %s), %zu points, method %s\n", s->file,
            units_display(p->md[0], UNIT_LENGTH, u), units_display(p->md[p->n - 1], UNIT_LENGTH, u),
            lu, units_display(p->md[p->n - 1] - p->md0, UNIT_LENGTH, u), lu, p->n,
            flatten_method_name(p->method));
    if (p->method == FLATTEN_CHORD)
        fprintf(fp, "# TVD: %s\n",
                p->tvd_from_file ? "from the file's TVD column"
                                 : "computed by minimum curvature (the file has no complete TVD "
                                   "column)");
    if (p->from_interp || p->to_interp)
        fprintf(fp, "# interpolated along the minimum-curvature arc: %s\n",
                p->from_interp && p->to_interp ? "first and last point"
                : p->from_interp               ? "first point"
                                               : "last point");
    fprintf(fp,
            "# departure from 2D: azimuth change %.2f deg (net %.2f deg), largest TVD "
            "difference %.2f %s at MD %.2f %s\n",
            p->azimuth_change * RAD2DEG, p->net_azimuth_change * RAD2DEG,
            units_display(p->max_tvd_dev, UNIT_LENGTH, u), lu,
            units_display(p->max_tvd_dev_md, UNIT_LENGTH, u), lu);
    if (isfinite(rmin))
        fprintf(fp, "# tightest radius of curvature (2D): %.1f %s at MD %.2f %s\n",
                units_display(rmin, UNIT_LENGTH, u), lu, units_display(at, UNIT_LENGTH, u), lu);
    if (scaled)
        fprintf(fp, "# scale factor %.4g (lab length %.3f %s)\n", p->factor,
                units_display((p->md[p->n - 1] - p->md0) / p->factor, UNIT_LENGTH, u), lu);
    c = table_print(t, fp, f);
    table_free(t);
    return c;
}

static int run(int argc, char **argv)
{
    struct flatten_args a = {NULL, NAN, NAN, NAN, FLATTEN_UNROLL, NAN, NAN};
    struct cmd_opts o;
    struct diag d;
    struct out out;
    struct survey *s;
    struct traj *t;
    struct profile *p;
    int status, first, rc;
    const struct option extra[] = {
        {"md-unit", required_argument, NULL, OPT_MD_UNIT},
        {"vs-azimuth", required_argument, NULL, OPT_VS_AZIMUTH},
        {"from", required_argument, NULL, OPT_FROM},
        {"to", required_argument, NULL, OPT_TO},
        {"method", required_argument, NULL, OPT_METHOD},
        {"scale", required_argument, NULL, OPT_SCALE},
        {"lab-length", required_argument, NULL, OPT_LAB_LENGTH},
        {NULL, 0, NULL, 0},
    };

    first = cmd_parse(&cmd_flatten_entry, argc, argv, extra, on_opt, &a, &o, &status);
    if (first < 0)
        return status;
    if (isfinite(a.scale) && isfinite(a.lab_length))
        return cmd_usage_error(&cmd_flatten_entry, "give --scale or --lab-length, not both");
    if (isfinite(a.from) && isfinite(a.to) && !(a.to > a.from))
        return cmd_usage_error(&cmd_flatten_entry, "--to (%g m) must be deeper than --from (%g m)",
                               a.to, a.from);
    s = cmd_survey_load(argv[first], a.md_unit, &status);
    if (s == NULL)
        return status;
    diag_clear(&d);
    t = traj_compute(s, a.vs_azimuth, &d);
    p = t ? profile_flatten(t, s, a.from, a.to, a.method, &d) : NULL;
    if (p == NULL) {
        traj_free(t);
        survey_free(s);
        return cmd_fail(&d);
    }
    if (isfinite(a.scale))
        profile_scale(p, a.scale);
    else if (isfinite(a.lab_length))
        profile_scale(p, profile_lab_factor(p, a.lab_length));
    if (p->azimuth_change > TRAJ_AZI_WARN)
        diag_warn(s->file, 0, 0,
                  "the section turns %.1f deg in azimuth (more than %.0f deg); its 2D profile "
                  "departs from the 3D well by up to %.2f m in TVD",
                  p->azimuth_change * RAD2DEG, TRAJ_AZI_WARN * RAD2DEG, p->max_tvd_dev);
    if (out_open(&out, o.output, &d) != 0)
        goto fail;
    if (o.format == OUT_JSON) {
        print_json(out.fp, p);
        rc = 0;
    } else {
        rc = print_table(out.fp, p, s, &a, o.format, o.units);
    }
    status = cmd_out_finish(&out, rc, o.output ? o.output : "stdout", "write error", &d);
    profile_free(p);
    traj_free(t);
    survey_free(s);
    return status;

fail:
    profile_free(p);
    traj_free(t);
    survey_free(s);
    return cmd_fail(&d);
}

const struct cmd_entry cmd_flatten_entry = {
    .name = "flatten",
    .summary = "flatten a survey section into a 2D profile, optionally scaled to the lab",
    .usage = "[--from MD] [--to MD] [--method unroll|chord|vsec] [--scale F | --lab-length L] "
             "SURVEY",
    .help = "options:\n"
            "  --from MD, --to MD    section to flatten (default: the whole survey); a bare\n"
            "                        number is metres, e.g. 740.5 or '2429 ft'\n"
            "  --method M            unroll (default): each interval a planar arc, MD and\n"
            "                        inclination kept exactly; chord: the thesis spreadsheet,\n"
            "                        dH = sqrt(dMD^2 - dTVD^2) with the file's TVD when it has\n"
            "                        one; vsec: projection on the vertical-section azimuth\n"
            "  --scale F             divide every length by F (lab = field / F)\n"
            "  --lab-length L        choose F so that the section is L long in the lab\n"
            "  --md-unit UNIT        unit of MD/TVD/N/E when the header names none\n"
            "  --vs-azimuth ANGLE    vertical-section azimuth for vsec (default: tie-in to last\n"
            "                        station)\n",
    .min_args = 1,
    .max_args = 1,
    .run = run,
};
