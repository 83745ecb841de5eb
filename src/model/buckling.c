/* Buckling loads and the tensile margin along a string (see buckling.h). */
#include "buckling.h"

#include <math.h>

#include "drag.h"

double buckling_sinusoidal(double ei, double w, double inc, double r)
{
    /* Dawson & Paslay 1984: F_s = 2 sqrt(E I w sin(a) / r) */
    double s = fabs(sin(inc));

    if (!(r > 0) || !(ei > 0) || !(w > 0))
        return NAN;
    return 2 * sqrt(ei * w * s / r);
}

double buckling_helical(double ei, double w, double inc, double r)
{
    /* Chen, Lin & Cheatham 1990: F_h = 2 sqrt(2) sqrt(E I w sin(a) / r) */
    return sqrt(2.0) * buckling_sinusoidal(ei, w, inc, r);
}

/* Length of [a, b] inside [from, to]. */
static double overlap(double a, double b, double from, double to)
{
    double lo = fmax(a, from), hi = fmin(b, to);

    return hi > lo ? hi - lo : 0;
}

/*
 * The part [*a, *b] of an interval md0..md1 where the linear excess
 * g0..g1 (compression less the load) is positive; 0 when there is none.
 */
static int exceeded(double md0, double md1, double g0, double g1, double *a, double *b)
{
    if (!(g0 > 0) && !(g1 > 0))
        return 0;
    *a = md0;
    *b = md1;
    if (g0 > 0 && g1 > 0)
        return 1;
    /* one end past the load: the root of the linear excess */
    if (g0 > 0)
        *b = md0 + (md1 - md0) * g0 / (g0 - g1);
    else
        *a = md0 + (md1 - md0) * -g0 / (g1 - g0);
    return 1;
}

/* Add interval i's buckled lengths for load fn (sinusoidal or helical). */
static void add_buckled(const struct drag_path *p, const struct buckling_pipe *pp,
                        const struct drag_station *st, size_t i,
                        double (*fn)(double, double, double, double), double from, double to,
                        double *top, double *len, double *len_sec)
{
    double f0 = fn(pp[i].ei, p->w[i], p->inc[i], pp[i].r);
    double f1 = fn(pp[i].ei, p->w[i], p->inc[i + 1], pp[i].r);
    double a, b;

    if (isnan(f0) || isnan(f1))
        return;
    if (!exceeded(p->md[i], p->md[i + 1], -st[i].tension - f0, -st[i + 1].tension - f1, &a, &b))
        return;
    if (isnan(*top) || a < *top)
        *top = a;
    *len += b - a;
    *len_sec += overlap(a, b, from, to);
}

void buckling_scan(const struct drag_path *p, const struct buckling_pipe *pp,
                   const struct drag_station *st_in, const struct drag_station *st_out,
                   double from, double to, struct buckling_limits *lim)
{
    size_t i, k;

    lim->comp_max = 0;
    lim->md_comp = NAN;
    lim->sin_top = lim->hel_top = NAN;
    lim->sin_len = lim->hel_len = lim->sin_len_sec = lim->hel_len_sec = 0;
    lim->have_hole = p->n > 1;
    lim->tensile = lim->overpull = lim->md_overpull = NAN;
    for (i = 0; i < p->n; i++)
        if (-st_in[i].tension > lim->comp_max) {
            lim->comp_max = -st_in[i].tension;
            lim->md_comp = p->md[i];
        }
    for (i = 0; i + 1 < p->n; i++) {
        if (isnan(pp[i].r))
            lim->have_hole = 0;
        if (!(p->md[i + 1] > p->md[i]))
            continue;
        add_buckled(p, pp, st_in, i, buckling_sinusoidal, from, to, &lim->sin_top, &lim->sin_len,
                    &lim->sin_len_sec);
        add_buckled(p, pp, st_in, i, buckling_helical, from, to, &lim->hel_top, &lim->hel_len,
                    &lim->hel_len_sec);
    }
    if (!lim->have_hole)
        lim->sin_top = lim->hel_top = lim->sin_len = lim->hel_len = lim->sin_len_sec =
            lim->hel_len_sec = NAN;
    for (i = 0; st_out != NULL && i + 1 < p->n; i++)
        for (k = i; k <= i + 1; k++) {
            /* the interval's pipe carries the tension at both its ends */
            double m = pp[i].tensile - st_out[k].tension;
            if (isfinite(m) && (isnan(lim->overpull) || m < lim->overpull)) {
                lim->overpull = m;
                lim->tensile = pp[i].tensile;
                lim->md_overpull = p->md[k];
            }
        }
}
