/*
 * Well trajectory by the minimum-curvature method, interpolation along its
 * arcs, and flattening of a section into a 2D (MD, inclination, TVD,
 * horizontal) profile for the lab rig.
 *
 * All values SI: lengths m, angles rad, rates (DLS, build, turn) rad/m.
 * Every function here is linear (or logarithmic) in the number of stations.
 */
#ifndef BENDRIG_TRAJECTORY_H
#define BENDRIG_TRAJECTORY_H

#include <stddef.h>

#include "angle.h"
#include "diag.h"
#include "survey.h"

/* Doglegs below this (rad) use the series expansion of the ratio factor. */
#define TRAJ_SMALL_DOGLEG 1e-4
/* Azimuth changes are not counted over intervals with an end inclined less
   than this (rad, 1 deg): near vertical the azimuth is meaningless. */
#define TRAJ_AZI_MIN_INC (1.0 * ANGLE_PI / 180.0)
/* flatten warns (stderr) when the section turns more than this (rad, 10 deg). */
#define TRAJ_AZI_WARN (10.0 * ANGLE_PI / 180.0)

/*
 * The computed trajectory, one entry per survey station.  Interval values
 * (dogleg, dls, build, turn) belong to the interval ENDING at station i; at
 * station 0 they refer to the interval from the vertical tie-in at MD 0 when
 * the survey has no tie-in (and md[0] > 0), else they are 0.
 */
struct traj {
    size_t n;
    double *md, *inc, *azi;     /* copied from the survey */
    double *tvd, *north, *east; /* m */
    double *dogleg;             /* rad */
    double *dls;                /* rad/m: dogleg / interval length */
    double *build, *turn;       /* rad/m: d(inc)/dMD, wrapped d(azi)/dMD */
    double *vsec;               /* m: horizontal displacement projected on vs_azimuth */
    double vs_azimuth;          /* rad, the one used */
    int vs_given;               /* 1: vs_azimuth was given, not the default */
    int tie_from_file;          /* 1: station 0 placed at the file's tie-in */
    double tie_md, tie_tvd, tie_north, tie_east; /* the tie-in point used */
};

/* A point on the trajectory (a station or interpolated). */
struct traj_point {
    double md, inc, azi, tvd, north, east;
};

/*
 * Compute the minimum-curvature trajectory of s (Bourgoyne et al., Applied
 * Drilling Engineering, eq. 8.25; ratio factor by series below
 * TRAJ_SMALL_DOGLEG).  vs_azimuth (rad) is the vertical-section azimuth;
 * NaN = the azimuth from the tie-in to the last station (0 if they
 * coincide).  Returns NULL with d set (EXIT_SYSTEM) when out of memory.
 * Caller frees with traj_free().
 */
struct traj *traj_compute(const struct survey *s, double vs_azimuth, struct diag *d);

/* Free a trajectory; traj_free(NULL) is a no-op. */
void traj_free(struct traj *t);

/*
 * The point at measured depth md, interpolated along the minimum-curvature
 * arc of its interval (O(log n)).  Returns 0, or -1 when md is outside
 * [md[0], md[n-1]].
 */
int traj_at(const struct traj *t, double md, struct traj_point *out);

/* The azimuth difference a2 - a1 wrapped to (-pi, pi] (359 -> 1 deg is +2 deg). */
double traj_wrap_azi(double a2, double a1);

/* Dogleg angle (rad) between directions (i1, a1) and (i2, a2), haversine form
   (accurate for tiny doglegs); the one dogleg of the program. */
double traj_dogleg(double i1, double a1, double i2, double a2);

/*
 * The tightest radius of curvature (m) of the 3D trajectory between from_md
 * and to_md: 1 / the largest DLS of any interval overlapping the range.
 * INFINITY when the section is straight.  *at_md (may be NULL) gets the MD of
 * the end of that interval.
 */
double traj_min_radius(const struct traj *t, double from_md, double to_md, double *at_md);

/* How a 3D section becomes a 2D profile. */
enum flatten_method {
    FLATTEN_UNROLL, /* each interval a planar arc of the same length from inc1 to inc2 */
    FLATTEN_CHORD,  /* thesis spreadsheet: dH = sqrt(dMD^2 - dTVD^2), TVD 3D (from file if given) */
    FLATTEN_VSEC,   /* projection onto the section's vertical plane (or a given azimuth) */
    FLATTEN_DOGLEG, /* each interval a planar arc through its 3D dogleg: keeps the bending */
};

/* The flattening methods' names, in enum order, NULL-terminated. */
extern const char *const flatten_method_names[];
/* Parse "unroll", "chord", "vsec" or "dogleg"; returns 0 or -1. */
int flatten_method_parse(const char *s, enum flatten_method *m);
/* The name of m ("unroll", ...). */
const char *flatten_method_name(enum flatten_method m);

/*
 * A 2D profile of a section.  Absolute columns: md, inc (the profile's own
 * inclination, the one the lab pipe is bent to), tvd, horiz (the horizontal
 * coordinate in the profile plane; it starts at the section's first
 * station's horizontal closure sqrt(N^2 + E^2) for unroll, chord and dogleg,
 * and is the vertical section for vsec), inc_3d (the survey's inclination
 * at the point: equal to inc for unroll and chord).  md0/tvd0/horiz0 are the
 * first station's values; relative columns are x - x0.  lab_* are the
 * relative columns divided by factor (1 until profile_scale()).
 *
 * What a planar rig loses (issue 21): the lateral offset of the 3D section
 * from the vertical plane that fits it best, and the bending: the 3D
 * section turns through dogleg_total, the profile through inc_travel.
 */
struct profile {
    size_t n;
    enum flatten_method method;
    double *md, *inc, *tvd, *horiz;
    double *lab_md, *lab_tvd, *lab_horiz;
    double *inc_3d;
    double md0, tvd0, horiz0;
    double factor;              /* length scale factor, field / lab */
    double azimuth_change;      /* rad: range (max - min) of the unwrapped azimuth
                                   across the section (intervals below
                                   TRAJ_AZI_MIN_INC not counted) */
    double net_azimuth_change;  /* rad: signed, last minus first (unwrapped) */
    double max_tvd_dev;         /* m: largest |TVD(2D) - TVD(3D, computed)| */
    double max_tvd_dev_md;      /* m: where */
    double plane_azimuth;       /* rad: the best-fitting vertical plane (least squares of
                                   the plan positions), oriented first to last point */
    double vs_azimuth;          /* rad: the azimuth vsec projected on (NaN for the others) */
    double lateral_max;         /* m: largest horizontal distance of the 3D section
                                   from that plane */
    double lateral_max_md;      /* m: where */
    double dogleg_total;        /* rad: sum of the 3D doglegs over the section */
    double inc_travel;          /* rad: sum of |d inc| of the profile (its bending) */
    int tvd_from_file;          /* chord only: 1 when TVD came from the file's TVD column */
    int from_interp, to_interp; /* 1 when the end station was interpolated */
};

/* Arrays in one profile's block. */
#define PROFILE_NARRAYS 8

/*
 * Flatten the section from_md..to_md of trajectory t (NaN = first / last
 * station) with method m.  End points between stations are interpolated
 * along the arc.  s is the survey t came from (for its TVD column; may be
 * NULL).  Returns NULL with d set (EXIT_BAD_INPUT: range outside the survey
 * or empty; EXIT_SYSTEM: out of memory).  Caller frees with profile_free().
 */
struct profile *profile_flatten(const struct traj *t, const struct survey *s, double from_md,
                                double to_md, enum flatten_method m, struct diag *d);

/* Set the scale factor (> 0) and recompute the lab columns. */
void profile_scale(struct profile *p, double factor);

/* The factor that makes the section lab_length long: (md[n-1] - md0) / lab_length. */
double profile_lab_factor(const struct profile *p, double lab_length);

/*
 * The tightest radius of curvature (m, field scale) of the 2D profile:
 * 1 / max |d(inc)/dMD| over its intervals; INFINITY when straight.
 */
double profile_min_radius(const struct profile *p, double *at_md);

/* Free a profile; profile_free(NULL) is a no-op. */
void profile_free(struct profile *p);

#endif
