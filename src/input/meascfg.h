/*
 * The `measurements:` block of a design: the rig logs to
 * calibrate against and what to fit (man/bendrig-design.5):
 *
 *     measurements:
 *       logs: [fit-example-log.csv]        # relative to the design file, or mappings:
 *       # - { file: run1.lvm, group: Rig, time: Time, bpos: { channel: Encoder, unit: mm },
 *       #     top: { channel: Load Cell, scale: 2000 N/V, offset: 12 N },
 *       #     bottom: { channel: Bottom, calibration: [[0 N, 0.01 V], [500 N, 0.26 V]] } }
 *       filter: { despike: 5, lowpass: 10 Hz } # on the loads (lowpass on the simulation too)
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
#include "riglog.h"
#include "simcfg.h"

/* Most logs one block may name. */
#define MEASCFG_MAX_LOGS 64

/* One named log file. */
struct meas_log {
    char path[4096];        /* resolved relative to the design file */
    int line, col;          /* where the design names it */
    struct riglog_spec spec; /* how to read it: path, channel mapping, filter */
};

struct meas_config {
    size_t nlogs;
    struct meas_log *logs; /* owned */
    struct fit_options fit;
    double steady_from, steady_to; /* s, NAN = automatic */
    int line;                      /* source line of the block */
    int fit_given;                 /* 1 when the block has a `fit:` entry */
    struct riglog_filter filter;   /* `filter:` (copied into every log's spec) */
};

#endif
