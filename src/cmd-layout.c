/*
 * bendrig layout DESIGN [-o FILE] [--model M] [--[no-]circulation]: the rig
 * drawing.  Sizes and checks the design, takes the recommended (field pipe,
 * chain pipe) pair and draws a to-scale side elevation of the lab rig with
 * numbered call-outs, a parts list, dimension lines, a scale bar and a
 * title block.  PDF, SVG or PNG by the output file's extension (default
 * layout.pdf).
 */
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "drag.h"
#include "job.h"
#include "layout.h"
#include "report.h"

extern const struct cmd_entry cmd_layout_entry;

/* Load, size, check and draw. */
static int run(int argc, char **argv)
{
    struct cmd_render ctx = {&cmd_layout_entry, DRAG_SOFT_STRING, -1};
    struct cmd_opts o;
    struct job_opts jo;
    struct job j;
    struct layout_input li;
    struct diag d;
    int status, first;

    first = cmd_parse(&cmd_layout_entry, argc, argv, cmd_render_longopts, cmd_render_opt, &ctx, &o,
                      &status);
    if (first < 0)
        return status;
    diag_clear(&d);
    job_opts_init(&jo);
    jo.model = ctx.model;
    jo.circulation = ctx.circulation;
    jo.full_design = 1;
    if (job_load(&j, argv[first], &jo, &d) < 0 || job_run(&j, JOB_CHECK, &d) < 0) {
        status = cmd_fail(&d);
    } else {
        report_layout(&j, &li);
        status =
            layout_write(o.output ? o.output : "layout.pdf", &li, &d) < 0 ? cmd_fail(&d) : EXIT_OK;
    }
    job_free(&j);
    return status;
}

const struct cmd_entry cmd_layout_entry = {
    .name = "layout",
    .summary = "draw the lab rig to scale (side elevation, parts list)",
    .usage = "DESIGN",
    .help = "  -o FILE             output file, .pdf, .svg or .png (default layout.pdf)\n"
            "  --model M           drag model for the sizing: chord, soft-string (default),\n"
            "                      discrete\n"
            "  --circulation       also draw the parts for future circulation tests\n"
            "                      (default: the design's lab.circulation)\n"
            "  --no-circulation    leave them out even when the design asks for them\n",
    .min_args = 1,
    .max_args = 1,
    .run = run,
};
