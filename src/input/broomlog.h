/*
 * Measured hookload against bit depth, for the broomstick (a rig's trip
 * log): a delimited file (csvread.h) with a header row naming the columns:
 *
 *     bit depth [m],hookload [kN]
 *     4337.6,212.4
 *
 * Columns (names after csv_header_split, any order, others ignored):
 *   bit depth / depth / md / bit md     the bit's measured depth (m unless
 *                                       the header says otherwise)
 *   hookload / hkl / hook load          the surface hookload (N unless ...)
 * Both are required in every row.  Everything is SI inside; nothing prints.
 */
#ifndef BENDRIG_BROOMLOG_H
#define BENDRIG_BROOMLOG_H

#include <stddef.h>

#include "diag.h"

struct broomlog {
    size_t n;
    double *md;       /* m, bit depth of each point */
    double *hookload; /* N */
};

/* Read path; a new log (free with broomlog_free), or NULL with d set (located errors). */
struct broomlog *broomlog_read(const char *path, struct diag *d);
/* Free a log; NULL is a no-op. */
void broomlog_free(struct broomlog *l);

#endif
