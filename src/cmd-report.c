/*
 * bendrig report DESIGN [-o FILE] [--model M] [--[no-]circulation]: the
 * multi-page A4 design report (summary, trajectory, lab profile, sizing
 * tables, static forces, checks and bill of materials, the simulation and
 * its comparison with the design's rig logs, survey appendix) as a PDF.  A
 * file with only `simulation:` and `measurements:` blocks gets a short
 * report of the simulation and the logs.  With SOURCE_DATE_EPOCH set, the
 * same input gives a byte-identical file.
 */
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "design.h"
#include "drag.h"
#include "report.h"

extern const struct cmd_entry cmd_report_entry;

/* Load, collect and write. */
static int run(int argc, char **argv)
{
    struct cmd_render ctx = {&cmd_report_entry, DRAG_SOFT_STRING, -1};
    struct cmd_opts o;
    struct design *des;
    struct report_data rd;
    struct diag d;
    int status, first;

    first = cmd_parse(&cmd_report_entry, argc, argv, cmd_render_longopts, cmd_render_opt, &ctx, &o,
                      &status);
    if (first < 0)
        return status;
    diag_clear(&d);
    des = report_load(argv[first], &d);
    if (des == NULL)
        return cmd_fail(&d);
    if (report_collect(des, ctx.model, &rd, &d) < 0) {
        design_free(des);
        return cmd_fail(&d);
    }
    if (ctx.circulation >= 0)
        rd.circulation = ctx.circulation;
    if (report_simulate(&rd, &d) < 0 || report_compare(&rd, &d) < 0) {
        report_data_free(&rd);
        design_free(des);
        return cmd_fail(&d);
    }
    status = report_write(o.output ? o.output : "report.pdf", &rd, &d) < 0 ? cmd_fail(&d) : EXIT_OK;
    report_data_free(&rd);
    design_free(des);
    return status;
}

const struct cmd_entry cmd_report_entry = {
    .name = "report",
    .summary = "write the multi-page PDF design report",
    .usage = "DESIGN",
    .help = "  -o FILE             output PDF (default report.pdf)\n"
            "  --model M           drag model for the sizing: chord, soft-string (default),\n"
            "                      discrete\n"
            "  --circulation       list the circulation-test parts (default: the design's\n"
            "                      lab.circulation)\n"
            "  --no-circulation    leave them out even when the design asks for them\n"
            "Set SOURCE_DATE_EPOCH for a reproducible document date.\n",
    .min_args = 1,
    .max_args = 1,
    .run = run,
};
