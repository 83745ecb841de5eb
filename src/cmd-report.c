/*
 * bendrig report DESIGN [-o FILE] [--model M]: the multi-page A4 design
 * report (summary, trajectory, lab profile, sizing tables, static forces,
 * checks and bill of materials, survey appendix) as a PDF.  With
 * SOURCE_DATE_EPOCH set, the same input gives a byte-identical file.
 */
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "design.h"
#include "drag.h"
#include "report.h"

extern const struct cmd_entry cmd_report_entry;

enum { OPT_MODEL = CMD_OPT_BASE };

/* Handle --model. */
static int report_opt(int key, const char *arg, void *ctx)
{
    enum drag_model *m = ctx;

    if (key == OPT_MODEL && drag_model_parse(arg, m) != 0) {
        cmd_usage_error(&cmd_report_entry,
                        "--model must be chord, soft-string or discrete, got '%s'", arg);
        return -1;
    }
    return 0;
}

/* Load, collect and write. */
static int run(int argc, char **argv)
{
    static const struct option longopts[] = {
        {"model", required_argument, NULL, OPT_MODEL},
        {NULL, 0, NULL, 0},
    };
    enum drag_model model = DRAG_SOFT_STRING;
    struct cmd_opts o;
    struct design *des;
    struct report_data rd;
    struct diag d;
    int status, first;

    first = cmd_parse(&cmd_report_entry, argc, argv, longopts, report_opt, &model, &o, &status);
    if (first < 0)
        return status;
    diag_clear(&d);
    des = design_load(argv[first], &d);
    if (des == NULL)
        return cmd_fail(&d);
    if (report_collect(des, model, &rd, &d) < 0) {
        design_free(des);
        return cmd_fail(&d);
    }
    if (report_simulate(&rd, &d) < 0) {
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
            "Set SOURCE_DATE_EPOCH for a reproducible document date.\n",
    .min_args = 1,
    .max_args = 1,
    .run = run,
};
