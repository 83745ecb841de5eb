/* Drawing a chart (plot.h) with cairo and pango. */
#ifndef BENDRIG_PLOT_CAIRO_H
#define BENDRIG_PLOT_CAIRO_H

#include <cairo.h>

#include "plot.h"

/*
 * Draw p into the box (x, y, w, h) of cr, in points, with pango text.
 * Returns 0, or -1 when a cairo error occurred.
 */
int plot_draw(cairo_t *cr, struct plot *p, double x, double y, double w, double h);

#endif
