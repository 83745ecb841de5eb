/*
 * Limits a string engineer checks with every drag run.
 *
 * Running in, where the string is in compression (axial force < 0), it
 * buckles when the compression passes
 *   sinusoidal: F_s = 2 sqrt(E I w sin(a) / r)          (Dawson & Paslay 1984)
 *   helical:    F_h = 2 sqrt(2) sqrt(E I w sin(a) / r)  (Chen, Lin & Cheatham 1990)
 * with w the buoyed weight per length, a the inclination and r the radial
 * clearance (hole or casing ID - pipe body OD) / 2.  Both are the
 * straight-hole loads: in a build the curvature raises them (Mitchell;
 * He & Kyllingstad 1995), so in a bend they are conservative.  In a
 * vertical hole they are 0: any compression there counts as buckled.
 *
 * Pulling out, the overpull margin is the least, over the string, of the
 * pipe body's tensile limit (minimum yield x body area, API 5DP grades in
 * catalog.h) less the tension there.
 * SI throughout; nothing here prints or reads files.
 */
#ifndef BENDRIG_BUCKLING_H
#define BENDRIG_BUCKLING_H

#include <stddef.h>

struct drag_path;
struct drag_station;

/* Per interval of a path: what the limits need of its pipe. */
struct buckling_pipe {
    double ei;      /* N m^2, E I of the pipe body */
    double r;       /* m, radial clearance, NAN = hole not given */
    double tensile; /* N, body tensile limit, NAN = no grade */
};

/* The limits along one string (one bit depth). */
struct buckling_limits {
    double comp_max;    /* N, largest compression running in (>= 0; 0 = none) */
    double md_comp;     /* m MD where it is (NAN when none) */
    double sin_top;     /* m MD of the shallowest point past F_s, NAN = none */
    double hel_top;     /* m MD of the shallowest point past F_h, NAN = none */
    double sin_len;     /* m of string past F_s */
    double hel_len;     /* m of string past F_h */
    double sin_len_sec; /* m of it inside [from, to] (the design's section) */
    double hel_len_sec;
    int have_hole;      /* 0: no clearance given, the buckling fields are NAN */
    double tensile;     /* N, the tensile limit where the margin is least, NAN = no grade */
    double overpull;    /* N, least tensile - tension pulling out; NAN = no grade */
    double md_overpull; /* m MD of that point */
};

/* Dawson & Paslay 1984 sinusoidal buckling load (N, a compression). */
double buckling_sinusoidal(double ei, double w, double inc, double r);
/* Chen, Lin & Cheatham 1990 helical buckling load: sqrt(2) x the sinusoidal (N). */
double buckling_helical(double ei, double w, double inc, double r);

/*
 * The limits on path p (n stations, intervals n - 1 with pipes pp[i]):
 * buckling from the running-in forces st_in, the section [from, to]
 * counted apart; the overpull margin from the pulling-out forces st_out
 * (may be NULL: overpull NAN).  Tension is linear between stations (exact
 * in straight intervals).
 */
void buckling_scan(const struct drag_path *p, const struct buckling_pipe *pp,
                   const struct drag_station *st_in, const struct drag_station *st_out,
                   double from, double to, struct buckling_limits *lim);

#endif
