/*
 * The rig drawing: a to-scale side elevation of the lab bent-pipe rig
 * (thesis chapter 3.3 and Appendix A, parts 1-20) drawn from the design's
 * numbers: bent pipe from the lab profile, transition and horizontal pipe,
 * the mass-spring chain before and (dashed) after the trip, both wirelines
 * with pulleys, load cells and velocity gauges, winch and counterweight on
 * their scaffolds, numbered call-outs, a parts list, dimension lines, a
 * scale bar and a title block.  Circulation parts only when asked for.
 *
 * The input is a plain struct of SI numbers (the command layer fills it from
 * the sizing result and the bill of materials), so this module knows no
 * design file and no model.
 */
#ifndef BENDRIG_LAYOUT_H
#define BENDRIG_LAYOUT_H

#include <stddef.h>

#include "diag.h"

/* Most chain blocks drawn. */
#define LAYOUT_MAX_BLOCKS 256

/* One rigid block of the chain at the start of the trip: lab MD of its ends (m). */
struct layout_block {
    double top, bottom;
};

struct layout_input {
    const char *name;   /* design name for the title block */
    const char *date;   /* "YYYY-MM-DD" */
    const char *source; /* survey file and section, one line; may be NULL */
    double factor;      /* field / lab length scale */

    /* Lab profile of the bent pipe: lab MD from 0 at the top, inclination (rad). */
    size_t n;
    const double *md, *inc;
    double bend_radius;          /* tightest lab radius of curvature (m), INFINITY = straight */
    double casing_od, casing_id; /* bent pipe (m) */

    /* Mass-spring chain. */
    const char *chain_pipe; /* its catalog id */
    double chain_od;        /* m */
    int nblock;
    struct layout_block block[LAYOUT_MAX_BLOCKS]; /* deepest first or top first: either */
    double block_length, block_mass;              /* each (m, kg) */
    double spring_stiffness;                      /* each (N/m) */
    double trip;                                  /* lab trip distance (m) */

    double wire_upper, wire_lower;           /* wireline lengths to buy (m) */
    double counterweight;                    /* kg */
    double lab_force_upper, lab_force_lower; /* N, for the load cell ranges */
    int circulation;                         /* 1 = draw the circulation parts (10, 12-16, 20) */
};

/* Room for every part of the parts list (thesis ch. 3.3 numbers 20). */
#define LAYOUT_MAX_PARTS 24

/* A call-out of the drawing: its number, name and size text (for the parts list). */
struct layout_part {
    int number;
    char name[48];
    char size[128];
};

/* Paper of the stand-alone drawing: A4 landscape (pt). */
#define LAYOUT_PAGE_W 841.890
#define LAYOUT_PAGE_H 595.276

/*
 * The parts list of the drawing (thesis ch. 3.3 numbering); parts 10, 12-16
 * and 20 only when in->circulation.  Fills up to max entries of parts;
 * returns how many.
 */
int layout_parts(const struct layout_input *in, struct layout_part *parts, int max);

/*
 * Draw the whole sheet (elevation, parts list, title block) into the box
 * (x, y, w, h) of cr, in points.  Returns 0, or -1 on a cairo error.  The
 * cairo type is opaque here so that callers need not include cairo.
 */
struct _cairo;
int layout_draw(struct _cairo *cr, const struct layout_input *in, double x, double y, double w,
                double h);

/*
 * Write the drawing to path (.pdf, .svg or .png by extension) atomically.
 * Returns 0, or -1 with d set (EXIT_SYSTEM).
 */
int layout_write(const char *path, const struct layout_input *in, struct diag *d);

/* The drawing scale used for a box of w x h pt: the N of "1:N". */
double layout_scale(const struct layout_input *in, double w, double h);

#endif
