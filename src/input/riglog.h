/*
 * Rig logs: what the lab rig's load cells and position gauge recorded
 * (thesis chapter 6.1, setup parts 6 and 7), read from a delimited file
 * (csvread.h) with one header row naming the columns and their units:
 *
 *     # time [s], block position [mm], top load [N], bottom load [N]
 *     time [s],bpos [mm],hkl [N],bottom [N]
 *     0.000,0.000,5414.1,3887.3
 *
 * Columns (names after csv_header_split, any order, others ignored):
 *   time                  required; s unless the header says otherwise
 *   bpos / position       upward travel of the travelling block (m)
 *   velocity              upward block velocity (m/s); integrated to a
 *                         position (trapezoidal rule) when there is no bpos
 *   hkl / top / top load  load on the top load cell (N)
 *   bottom / bottom load  load on the bottom load cell (N)
 * A log needs time, a position or a velocity, and at least one load.  Time
 * may be non-uniform but must increase: a repeated time or a step back is an
 * error at its cell; a step longer than RIGLOG_GAP_FACTOR times the median
 * step is a gap, reported as a warning with its line, and one longer than
 * RIGLOG_MAX_GAP_FACTOR medians is an error (separate runs in one file).
 * Times are kept relative to the first sample (t0), so a log stamped in
 * Unix-epoch seconds simulates exactly as the same log starting at 0.  A blank load cell is
 * "not measured" (NAN) and is left out of fits.  Everything is SI inside.
 * Nothing here prints: warnings are kept in the struct for the command.
 */
#ifndef BENDRIG_RIGLOG_H
#define BENDRIG_RIGLOG_H

#include <stddef.h>

#include "diag.h"

/* A time step longer than this many median steps is reported as a gap. */
#define RIGLOG_GAP_FACTOR 5.0
/* A step longer than this many median steps is refused: the log holds separate runs. */
#define RIGLOG_MAX_GAP_FACTOR 1000.0
/* Most warnings kept per log (later ones are counted only). */
#define RIGLOG_MAX_WARNINGS 32
/* Fewest samples a log must have. */
#define RIGLOG_MIN_SAMPLES 2

/* One located warning (a gap in the time column). */
struct riglog_warning {
    int line, col;
    char msg[256];
};

struct riglog {
    char file[4096];       /* name used in messages */
    size_t n;              /* samples */
    double t0;             /* s, the first sample's time as read */
    double *t;             /* s since the first sample (t[0] = 0), strictly increasing */
    double *pos;           /* m, upward block travel */
    double *top;           /* N, NAN where blank; NULL when the log has no top load */
    double *bottom;        /* N, NAN where blank; NULL when the log has no bottom load */
    int *line;             /* source line of each sample */
    int pos_from_velocity; /* 1 when pos was integrated from a velocity column */
    size_t ntop, nbottom;  /* load samples present (not blank) */
    double dt_median;      /* s, median time step */
    size_t nwarn, nwarn_dropped;
    struct riglog_warning warn[RIGLOG_MAX_WARNINGS];
};

/*
 * Read the log at path.  Returns a new log (caller frees with riglog_free),
 * or NULL with d set (EXIT_BAD_INPUT located at the offending cell, as
 * "FILE:LINE:COL: error: ..."; EXIT_SYSTEM when out of memory).
 */
struct riglog *riglog_read(const char *path, struct diag *d);

/* As riglog_read(), from len bytes of buf; name is used in messages. */
struct riglog *riglog_parse(const char *buf, size_t len, const char *name, struct diag *d);

/* Free a log; NULL is a no-op. */
void riglog_free(struct riglog *log);

/* The block position (m) at time t, linear between samples, held outside. */
double riglog_pos_at(const struct riglog *log, double t);

#endif
