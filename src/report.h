/*
 * The design report: a multi-page A4 PDF a supervisor can review without
 * the spreadsheet (summary, field trajectory, lab profile with the chain,
 * the Appendix D sizing tables, static forces of every drag model, checks,
 * similarity and bill of materials, the simulated hookload, and the survey
 * appendix).
 *
 * Two steps: report_collect() runs the models a report shows on a loaded
 * design and keeps their results in a plain struct (no cairo); report_write()
 * draws that struct.  report_layout() turns the same data into the input of
 * the rig drawing (layout.h).
 */
#ifndef BENDRIG_REPORT_H
#define BENDRIG_REPORT_H

#include <stddef.h>

#include "check.h"
#include "diag.h"
#include "drag.h"
#include "fit.h"
#include "layout.h"
#include "scale.h"

struct design;
struct profile;
struct chain;
struct chain_result;

/* Static drag models compared on the forces page (chord, soft-string, discrete). */
#define REPORT_NMODELS 3

/* Per-station forces of one drag model along the recommended field pipe's path. */
struct report_drag {
    enum drag_model model;
    size_t n;
    struct drag_station *st;                  /* n stations, owned */
    struct drag_summary sum[SCALE_MAX_PIPES]; /* per field candidate, over the section */
    int ok;                                   /* 0 when the model failed (see why) */
    char why[160];
};

/* One rig log of the design's `measurements:` block against the simulation (issue 8). */
struct report_meas {
    char file[256];                /* the log's file name */
    struct riglog *log;            /* owned */
    struct chain_result *run;      /* owned: the design's chain driven by the log's position */
    struct fit_compare cmp[2];     /* top, bottom (n = 0 when the log lacks that load) */
    struct chain_result *run_fit;  /* owned: the same with the fitted parameters, or NULL */
    struct fit_compare cmp_fit[2]; /* of run_fit */
};

struct report_data {
    const struct design *des;   /* borrowed */
    int model;                  /* drag model of the sizing (enum drag_model) */
    struct scale_result *size;  /* owned */
    struct check_result *check; /* owned */
    struct profile *prof;       /* owned: the section flattened (unroll), lab columns set */
    struct report_drag drag[REPORT_NMODELS];
    long cand, chain;         /* the recommended pair (best passing, else the least bad) */
    int recommended;          /* 1 when that pair passes every check */
    struct chain *sim_chain;  /* owned; NULL when not simulated (report_simulate) */
    struct chain_result *sim; /* owned; NULL when not simulated */
    int circulation;          /* 1: the rig has the circulation-test parts (lab.circulation) */
    size_t nmeas;             /* logs compared (report_compare), 0 when none */
    struct report_meas *meas; /* owned, nmeas entries */
    struct fit_result *fit;   /* owned: the calibration the design asks for, or NULL */
    double fit_sheave;        /* fitted sheave friction factor (0 when not fitted) */
    char fit_why[256];        /* why the fit is missing when it was asked for ("" = ok) */
    char date[32];            /* YYYY-MM-DD of the document date */
    char source[256];         /* "survey FILE, section MD a to b m" */
};

/*
 * Size, check and run every drag model for des (sizing with model, an enum
 * drag_model).  Fills rd (free with report_data_free); returns 0, or -1
 * with d set.
 */
int report_collect(const struct design *des, int model, struct report_data *rd, struct diag *d);
/*
 * When the design has a simulation block, build its chain and run it with
 * every block's motion stored, into rd->sim_chain and rd->sim.  Returns 0
 * (also when there is nothing to simulate), or -1 with d set.
 */
int report_simulate(struct report_data *rd, struct diag *d);
/*
 * When the design has a `measurements:` block, drive its simulation chain
 * with each log's measured block position and compare the loads
 * (fit_compare_run); when the block has a `fit:` entry, also calibrate
 * (fit_run) and rerun with the fitted parameters.  Returns 0 (also when
 * there is nothing to compare, or when only the fit fails: see fit_why), or
 * -1 with d set (a log that cannot be read, a simulation that fails).
 */
int report_compare(struct report_data *rd, struct diag *d);
/*
 * Load a design for the report: a full design (design_load), or a file
 * with only `simulation:` and `measurements:` blocks (no `survey:`), which
 * gives a design whose survey is NULL and whose report holds the summary,
 * the simulation and the comparison with the logs.  NULL with d set.
 */
struct design *report_load(const char *path, struct diag *d);
/* Free what rd owns; safe on a zeroed struct. */
void report_data_free(struct report_data *rd);

/* Fill the rig drawing's input from rd's recommended pair (pointers into rd stay valid). */
void report_layout(const struct report_data *rd, struct layout_input *li);

/* Write the report PDF to path atomically; returns 0, or -1 with d set. */
int report_write(const char *path, const struct report_data *rd, struct diag *d);

#endif
