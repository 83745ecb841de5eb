/*
 * The `measurements:` block of a design (issue 8): the rig logs to
 * calibrate against and what to fit (man/bendrig-design.5):
 *
 *     measurements:
 *       logs: [fit-example-log.csv]        # relative to the design file
 *       loads: top                         # top, bottom or both (default)
 *       fit:
 *         friction: { initial: 0.2, min: 0, max: 0.8 }
 *         damping: { initial: 300 N*s/m }
 *         block_friction: false            # or true / { initial, min, max }
 *         stochastic_amplitude: false
 *         sheave_friction: false
 *         sheave_wrap: 180 deg
 *         max_iterations: 100
 *       steady: { from: 6 s, to: 8 s }     # eq. (8) window (default: last quarter)
 *
 * meascfg_parse() and meascfg_free() are declared in simcfg.h (the design
 * loader's hook); the struct is defined here.
 */
#ifndef BENDRIG_MEASCFG_H
#define BENDRIG_MEASCFG_H

#include <stddef.h>

#include "fitdef.h"
#include "simcfg.h"

/* Most logs one block may name. */
#define MEASCFG_MAX_LOGS 64

/* One named log file. */
struct meas_log {
    char path[4096]; /* resolved relative to the design file */
    int line, col;   /* where the design names it */
};

struct meas_config {
    size_t nlogs;
    struct meas_log *logs; /* owned */
    struct fit_options fit;
    double steady_from, steady_to; /* s, NAN = automatic */
    int line;                      /* source line of the block */
    int fit_given;                 /* 1 when the block has a `fit:` entry */
};

#endif
