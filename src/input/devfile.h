/*
 * Petrel/ResInsight deviation files (.dev): an optional "WELLNAME: name"
 * line, '#' comment lines (the last one before the data may name the
 * columns, e.g. "# X Y TVD MD DLS"; default X Y TVD MD), whitespace-separated
 * numbers, and a row starting with -999 that ends the well.  Z (elevation,
 * up) is accepted instead of TVD.  The rows are positions, so inclination and
 * azimuth are recovered by inverting minimum curvature between consecutive
 * points (devfile_invert).  X/Y are map coordinates: the survey's North/East
 * start at 0 at the first point, which is the tie-in (its TVD from the file),
 * and the azimuths are grid azimuths (a grid convergence applies).
 */
#ifndef BENDRIG_DEVFILE_H
#define BENDRIG_DEVFILE_H

#include <stddef.h>

#include "diag.h"
#include "survey.h"

/* Largest file devfile_read() accepts, bytes. */
#define DEVFILE_MAX_BYTES (256u * 1024u * 1024u)

/* Read a .dev file (opt->trajectory picks a WELLNAME; default the first well). */
struct survey *devfile_read(const char *path, const struct survey_opts *opt, struct diag *d);

/* As devfile_read(), from len bytes of buf; name is used in messages. */
struct survey *devfile_parse(const char *buf, size_t len, const char *name,
                             const struct survey_opts *opt, struct diag *d);

/*
 * Inclination and azimuth (rad) at n >= 2 points given by MD (m, increasing)
 * and position (north, east, tvd in m), such that minimum curvature from
 * them reproduces every point: each interval's chord bisects its end
 * tangents, and the chord/MD ratio fixes its dogleg.  The first tangent's
 * roll about the first chord is the one that best fits the later intervals'
 * doglegs (with two points: the arc in the vertical plane).  A chord may
 * exceed its MD interval by tol (m, the rounding of the numbers it came
 * from; such an interval is straight).  Returns 0; -1 with bad set to the
 * index of a point whose chord is longer than its MD interval allows; or -2
 * with bad set to a point that no arc from the previous tangent reaches
 * within 0.05 m + tol (the points are not on a minimum-curvature path).
 */
int devfile_invert(size_t n, const double *md, const double *north, const double *east,
                   const double *tvd, double tol, double *inc, double *azi, size_t *bad);

#endif
