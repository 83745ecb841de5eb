/*
 * Drawing the broomstick (broomstick.h): the chart alone as a PDF, SVG or
 * PNG page (bendrig broomstick --format pdf), and the report's section of
 * the field string with the design's friction marked (report.c calls
 * report_broom()).  Only draws: the job and broomstick_run() compute.
 */
#ifndef BENDRIG_REPORT_BROOM_H
#define BENDRIG_REPORT_BROOM_H

#include "diag.h"
#include "page.h"

struct broom_result;
struct broomlog;
struct design;
struct job;

/* Most friction curves drawn (the plot's series less static, design and log). */
#define BROOM_PLOT_MAX_CURVES (PLOT_MAX_SERIES - 3)

/*
 * The chart of r (log may be NULL) for pipe over des's well, to path in
 * format f.  Returns 0, or -1 with d set (no file is left behind).
 */
int broom_draw_file(const char *path, enum page_format f, const struct design *des,
                    const char *pipe, const struct broom_result *r, const struct broomlog *log,
                    struct diag *d);

/* The report's broomstick section from j->broom (nothing when it was not computed). */
void report_broom(struct page_doc *doc, const struct job *j);

#endif
