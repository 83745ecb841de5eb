/*
 * The broomstick: surface hookload against bit depth while tripping, the
 * standard torque-and-drag chart.  The string (a pipe, or the design's field
 * string with its pieces counted from the bit) is moved up the hole joint by
 * joint from the bottom of the design's well; at each bit depth the
 * soft-string model (drag.h) over the whole string gives the pick-up
 * (pulling out) and slack-off (running in) hookload for each friction
 * factor, the static / free-rotating line (mu = 0, the string's weight
 * projected on the vertical), and both with the design's own friction.
 * Every hookload includes the travelling block (field.block_weight).
 * Running in, the buckling module (buckling.h) says where the string in
 * compression passes its sinusoidal and helical loads; pulling out, the
 * margin of the surface tension to the pipe body's tensile limit.
 * SI throughout; nothing here prints or reads files.
 */
#ifndef BENDRIG_BROOMSTICK_H
#define BENDRIG_BROOMSTICK_H

#include <stddef.h>

#include "buckling.h"
#include "diag.h"
#include "drag.h"

struct design;
struct pipe;

/* Default step of the bit depth: one range-2 joint, 30 ft (m). */
#define BROOM_DEFAULT_JOINT 9.144
/* The step of the report's broomstick: a stand of three joints (m). */
#define BROOM_REPORT_JOINT (3 * BROOM_DEFAULT_JOINT)
/* The default friction factors: 0.10 to 0.40 in steps of 0.05. */
#define BROOM_DEFAULT_FRICTIONS "0.1:0.4:0.05"
/* Most friction factors of one chart, and most bit depths. */
#define BROOM_MAX_FRICTIONS 64
#define BROOM_MAX_DEPTHS 100000

struct broom_opts {
    double joint; /* m, the step of the bit depth (> 0) */
    size_t nmu;   /* friction factors, 0..BROOM_MAX_FRICTIONS */
    double mu[BROOM_MAX_FRICTIONS];
    enum drag_model model; /* DRAG_SOFT_STRING or DRAG_DISCRETE */
};

struct broom_result {
    size_t ndepth, nmu;
    double *depth;     /* m MD of the bit, increasing (ndepth) */
    double *tvd;       /* m TVD of the bit */
    double *stat;      /* N, static hookload (mu = 0) */
    double *pick_up;   /* N, [k * ndepth + i] for friction mu[k], pulling out */
    double *slack_off; /* N, the same running in */
    double *mu;        /* the friction factors (nmu) */
    double *design_pu; /* N, pick-up with the design's friction (ndepth) */
    double *design_so; /* N, slack-off with the design's friction */
    struct buckling_limits *lim; /* ndepth: running in and pulling out, design friction */
    double block;             /* N, the travelling block in every hookload */
    double design_mu;         /* the design's friction at the section top (for labels) */
    char design_mu_label[48]; /* "0.30", or "0.20 cased / 0.30 open" when they differ */
    double w_top;             /* N/m, buoyed weight per length of the top pipe */
};

/* Parse "A:B:STEP" (or one number) into o->mu; 0, or -1 with a message in why. */
int broomstick_parse_frictions(const char *s, struct broom_opts *o, char *why, size_t size);

/*
 * The broomstick of pipe (NULL = the design's field string) over des's
 * well.  Returns 0 with a new result in *out (free with
 * broom_result_free), or -1 with d set.
 */
int broomstick_run(const struct design *des, const struct pipe *pipe, const struct broom_opts *o,
                   struct broom_result **out, struct diag *d);

/*
 * The limits of pipe (NULL = the field string) on a path from the surface
 * (drag_path_surface or drag_path_trip) with the design's friction, model m:
 * buckling running in, the overpull margin pulling out.  0, or -1 with d set.
 */
int broomstick_limits(const struct design *des, const struct pipe *pipe, enum drag_model m,
                      const struct drag_path *top, struct buckling_limits *lim, struct diag *d);

/* As broomstick_limits() on the whole string from the surface to the bottom. */
int broomstick_field_limits(const struct design *des, const struct pipe *pipe, enum drag_model m,
                            struct buckling_limits *lim, struct diag *d);

/* Free a result; NULL is a no-op. */
void broom_result_free(struct broom_result *r);

#endif
