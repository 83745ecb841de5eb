/*
 * What a calibration of the dynamic chain fits and how (the design's
 * `measurements: fit:` block), as the design loader reads it; the fit itself
 * is fit.h.
 */
#ifndef BENDRIG_FITDEF_H
#define BENDRIG_FITDEF_H

#include "angle.h"

/* Defaults (documented in man/bendrig-design.5). */
#define FIT_DEFAULT_MAX_ITER 100
#define FIT_DEFAULT_XTOL 1e-10                         /* relative step in q that ends the fit */
#define FIT_DEFAULT_GTOL 1e-12                         /* scaled gradient that ends the fit */
#define FIT_DEFAULT_FD_STEP 1e-5                       /* forward-difference step in q */
#define FIT_DEFAULT_MU_MAX 1.0                         /* upper bound of friction factors */
#define FIT_DEFAULT_SHEAVE_WRAP ANGLE_PI               /* rad: wireline turns 180 deg */
#define FIT_STEADY_FRACTION 0.25 /* automatic steady window: the last quarter of the log */

/* The kinds of parameters a fit can estimate. */
enum fit_kind {
    FIT_FRICTION,       /* one friction factor for every block */
    FIT_DAMPING,        /* N*s/m, one damping for every block */
    FIT_BLOCK_FRICTION, /* one friction factor per block (replaces FIT_FRICTION) */
    FIT_STOCHASTIC,     /* eq. (9) amplitude (friction-factor standard deviation) */
    FIT_SHEAVE,         /* friction factor of the top sheave (capstan, wrap angle) */
    FIT_KIND_COUNT
};

/* Initial value and bounds of one kind; NAN = the default (see fit.c). */
struct fit_bound {
    int enabled;              /* friction and damping are always fitted */
    double initial, min, max; /* SI; max may be INFINITY */
};

/* What to fit and how (the `measurements: fit:` block). */
struct fit_options {
    struct fit_bound bound[FIT_KIND_COUNT];
    double sheave_wrap;      /* rad, wrap angle of the top wireline on the sheave */
    int use_top, use_bottom; /* 1 = fit this load when the log has it; 0 = ignore it */
    int max_iter;
    double xtol, gtol, fd_step;
};

/* Set o to the defaults: friction and damping fitted, both loads, GSL tolerances. */
void fit_options_default(struct fit_options *o);

/* Name of a kind ("friction", "damping", "block_friction", ...). */
const char *fit_kind_name(enum fit_kind k);

#endif
