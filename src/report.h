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
/* Free what rd owns; safe on a zeroed struct. */
void report_data_free(struct report_data *rd);

/* Fill the rig drawing's input from rd's recommended pair (pointers into rd stay valid). */
void report_layout(const struct report_data *rd, struct layout_input *li);

/* Write the report PDF to path atomically; returns 0, or -1 with d set. */
int report_write(const char *path, const struct report_data *rd, struct diag *d);

#endif
