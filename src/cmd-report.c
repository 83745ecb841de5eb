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
#include "drag.h"
#include "job.h"
#include "report.h"

extern const struct cmd_entry cmd_report_entry;

/* The defaults of the command's options (copied into its context before parsing). */
static const struct cmd_render render_default = {&cmd_report_entry, DRAG_SOFT_STRING, -1};

/* Run the whole job and draw it. */
static int run(const struct cmd_call *c)
{
    const struct cmd_render *r = c->ctx;
    struct job_opts jo;
    struct job j;
    struct diag d;
    int status;

    diag_clear(&d);
    job_opts_init(&jo);
    jo.model = r->model;
    jo.circulation = r->circulation;
    cmd_pair_apply(c, &jo);
    jo.budget = c->opts.budget;
    if (job_load(&j, c->args[0], &jo, &d) < 0 || job_run(&j, JOB_ALL, &d) < 0)
        status = cmd_fail(&d);
    else
        status = report_write(c->opts.output ? c->opts.output : "report.pdf", &j, &d) < 0
                     ? cmd_fail(&d)
                     : EXIT_OK;
    job_free(&j);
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
    .longopts = cmd_render_longopts,
    .opt = cmd_render_opt,
    .ctx_size = sizeof(struct cmd_render),
    .ctx_default = &render_default,
    .common = CMD_OUTPUT | CMD_PAIR | CMD_BUDGET,
    .format = OUT_TABLE,
    .draws = 1,
    .run = run,
};
