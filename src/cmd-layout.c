/*
 * bendrig layout DESIGN [-o FILE] [--model M] [--[no-]circulation]: the rig
 * drawing.  Sizes and checks the design, takes the recommended (field pipe,
 * chain pipe) pair and draws a to-scale side elevation of the lab rig with
 * numbered call-outs, a parts list, dimension lines, a scale bar and a
 * title block.  PDF, SVG or PNG by --format or else by the output file's
 * extension (default layout.pdf).
 */
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "drag.h"
#include "job.h"
#include "layout.h"
#include "report.h"

extern const struct cmd_entry cmd_layout_entry;

/*
 * Take --format F / --format=F (pdf, svg or png: the drawing's formats, not the
 * tables' ones that cmd_parse knows) out of argv; *f and *given are set when
 * given.  Returns the new argc, or -1 after a usage error.  (Until the command
 * table declares each command's formats; then this goes.)
 */
static int take_format(int argc, char **argv, enum page_format *f, int *given)
{
    int i, n = 1;

    for (i = 1; i < argc; i++) {
        const char *v = NULL;
        if (strcmp(argv[i], "--") == 0) {
            while (i < argc)
                argv[n++] = argv[i++];
            break;
        }
        if (strcmp(argv[i], "--format") == 0) {
            if (i + 1 >= argc) {
                cmd_usage_error(&cmd_layout_entry, "option '--format' needs an argument");
                return -1;
            }
            v = argv[++i];
        } else if (strncmp(argv[i], "--format=", 9) == 0)
            v = argv[i] + 9;
        if (v == NULL) {
            argv[n++] = argv[i];
            continue;
        }
        if (page_format_parse(v, f) != 0) {
            cmd_usage_error(&cmd_layout_entry, "--format must be pdf, svg or png, got '%s'", v);
            return -1;
        }
        *given = 1;
    }
    argv[n] = NULL;
    return n;
}

/* Load, size, check and draw. */
static int run(int argc, char **argv)
{
    struct cmd_render ctx = {&cmd_layout_entry, DRAG_SOFT_STRING, -1};
    struct cmd_opts o;
    struct job_opts jo;
    struct job j;
    struct layout_input li;
    struct diag d;
    enum page_format f = PAGE_PDF;
    char def[16];
    int status, first, fgiven = 0;

    argc = take_format(argc, argv, &f, &fgiven);
    if (argc < 0)
        return EXIT_USAGE;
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
        if (!fgiven && o.output)
            f = page_format_of(o.output);
        snprintf(def, sizeof def, "layout.%s", page_format_name(f));
        status =
            layout_write_as(o.output ? o.output : def, &li, f, &d) < 0 ? cmd_fail(&d) : EXIT_OK;
    }
    job_free(&j);
    return status;
}

const struct cmd_entry cmd_layout_entry = {
    .name = "layout",
    .summary = "draw the lab rig to scale (side elevation, parts list)",
    .usage = "DESIGN",
    .help = "  -o FILE             output file (default layout.pdf, .svg or .png)\n"
            "  --format F          pdf, svg or png (default: by FILE's extension, else pdf)\n"
            "  --model M           drag model for the sizing: chord, soft-string (default),\n"
            "                      discrete\n"
            "  --circulation       also draw the parts for future circulation tests\n"
            "                      (default: the design's lab.circulation)\n"
            "  --no-circulation    leave them out even when the design asks for them\n",
    .min_args = 1,
    .max_args = 1,
    .run = run,
};
