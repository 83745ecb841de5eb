/* Minimum-curvature trajectory, interpolation along its arcs, and 2D flattening. */
#include "trajectory.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "angle.h"
#include "names.h"

/* Two MDs closer than this (m) are the same point when cutting a section. */
#define TRAJ_MD_EPS 1e-9
/* Inclination changes below this (rad) use the series of sin(x)/x when unrolling. */
#define TRAJ_SMALL_DINC 1e-4

double traj_wrap_azi(double a2, double a1)
{
    double d = fmod(a2 - a1, 2 * ANGLE_PI);

    if (d > ANGLE_PI)
        d -= 2 * ANGLE_PI;
    else if (d <= -ANGLE_PI)
        d += 2 * ANGLE_PI;
    return d;
}

/*
 * Dogleg angle between directions (i1, a1) and (i2, a2), in the haversine
 * form of cos(b) = cos(i2 - i1) - sin i1 sin i2 (1 - cos(a2 - a1))
 * (Bourgoyne et al., Applied Drilling Engineering, eq. 8.25), which keeps
 * its accuracy for tiny doglegs.
 */
double traj_dogleg(double i1, double a1, double i2, double a2)
{
    double si = sin(0.5 * (i2 - i1)), sa = sin(0.5 * (a2 - a1));
    double h = si * si + sin(i1) * sin(i2) * sa * sa;

    if (h < 0)
        h = 0;
    if (h > 1)
        h = 1;
    return 2.0 * asin(sqrt(h));
}

/*
 * Minimum-curvature ratio factor RF = (2/b) tan(b/2) (Applied Drilling
 * Engineering eq. 8.25); below TRAJ_SMALL_DOGLEG its Taylor series
 * 1 + b^2/12 + b^4/120, which avoids 0/0.
 */
static double ratio_factor(double b)
{
    double b2 = b * b;

    if (b < TRAJ_SMALL_DOGLEG)
        return 1.0 + b2 / 12.0 + b2 * b2 / 120.0;
    return 2.0 / b * tan(0.5 * b);
}

/* sin(x)/x, by its series for small x. */
static double sinc(double x)
{
    if (fabs(x) < TRAJ_SMALL_DINC)
        return 1.0 - x * x / 6.0;
    return sin(x) / x;
}

/*
 * Position step over an interval of length dmd between directions 1 and 2
 * with dogleg b: minimum curvature (Applied Drilling Engineering eq. 8.25),
 * dTVD = dmd/2 (cos i1 + cos i2) RF, dN = dmd/2 (sin i1 cos a1 + sin i2 cos a2) RF,
 * dE = dmd/2 (sin i1 sin a1 + sin i2 sin a2) RF.
 */
static void mc_step(double dmd, double i1, double a1, double i2, double a2, double b, double *dtvd,
                    double *dn, double *de)
{
    double k = 0.5 * dmd * ratio_factor(b);

    *dtvd = k * (cos(i1) + cos(i2));
    *dn = k * (sin(i1) * cos(a1) + sin(i2) * cos(a2));
    *de = k * (sin(i1) * sin(a1) + sin(i2) * sin(a2));
}

void traj_free(struct traj *t)
{
    if (t == NULL)
        return;
    free(t->md);
    free(t);
}

struct traj *traj_compute(const struct survey *s, double vs_azimuth, struct diag *d)
{
    struct traj *t;
    size_t n = s->n, i;
    double *block;
    const int narr = 12;

    t = calloc(1, sizeof *t);
    block = n > 0 ? malloc((size_t)narr * n * sizeof *block) : NULL;
    if (t == NULL || block == NULL) {
        free(t);
        free(block);
        diag_set(d, EXIT_SYSTEM, s->file, 0, 0, "out of memory");
        return NULL;
    }
    /* One allocation holds every array; t->md owns it. */
    t->n = n;
    t->md = block;
    t->inc = block + n;
    t->azi = block + 2 * n;
    t->tvd = block + 3 * n;
    t->north = block + 4 * n;
    t->east = block + 5 * n;
    t->dogleg = block + 6 * n;
    t->dls = block + 7 * n;
    t->build = block + 8 * n;
    t->turn = block + 9 * n;
    t->vsec = block + 10 * n;
    /* block + 11 n is spare */
    memcpy(t->md, s->md, n * sizeof *t->md);
    memcpy(t->inc, s->inc, n * sizeof *t->inc);
    memcpy(t->azi, s->azi, n * sizeof *t->azi);

    if (s->has_tie) {
        /* Station 0 is the tie-in point given by the file. */
        t->tie_from_file = 1;
        t->tie_md = s->md[0];
        t->tie_tvd = s->tie_tvd;
        t->tie_north = s->tie_north;
        t->tie_east = s->tie_east;
        t->tvd[0] = s->tie_tvd;
        t->north[0] = s->tie_north;
        t->east[0] = s->tie_east;
        t->dogleg[0] = t->dls[0] = t->build[0] = t->turn[0] = 0;
    } else {
        /* Tied on vertically at MD 0: (TVD, N, E) = 0, inclination 0 there. */
        double dmd = s->md[0], b = s->inc[0];
        t->tie_from_file = 0;
        t->tie_md = t->tie_tvd = t->tie_north = t->tie_east = 0;
        mc_step(dmd, 0, s->azi[0], s->inc[0], s->azi[0], b, &t->tvd[0], &t->north[0], &t->east[0]);
        t->dogleg[0] = dmd > 0 ? b : 0;
        t->dls[0] = dmd > 0 ? b / dmd : 0;
        t->build[0] = dmd > 0 ? s->inc[0] / dmd : 0;
        t->turn[0] = 0;
    }
    for (i = 1; i < n; i++) {
        double dmd = t->md[i] - t->md[i - 1];
        double b = traj_dogleg(t->inc[i - 1], t->azi[i - 1], t->inc[i], t->azi[i]);
        double dt, dn, de;

        mc_step(dmd, t->inc[i - 1], t->azi[i - 1], t->inc[i], t->azi[i], b, &dt, &dn, &de);
        t->tvd[i] = t->tvd[i - 1] + dt;
        t->north[i] = t->north[i - 1] + dn;
        t->east[i] = t->east[i - 1] + de;
        t->dogleg[i] = b;
        t->dls[i] = b / dmd;
        t->build[i] = (t->inc[i] - t->inc[i - 1]) / dmd;
        t->turn[i] = traj_wrap_azi(t->azi[i], t->azi[i - 1]) / dmd;
    }
    t->vs_given = isfinite(vs_azimuth);
    if (!isfinite(vs_azimuth)) {
        double dn = t->north[n - 1] - t->tie_north, de = t->east[n - 1] - t->tie_east;
        vs_azimuth = (dn == 0 && de == 0) ? 0 : atan2(de, dn);
        if (vs_azimuth < 0)
            vs_azimuth += 2 * ANGLE_PI;
    }
    t->vs_azimuth = vs_azimuth;
    /* Vertical section: horizontal position projected on the VS azimuth. */
    for (i = 0; i < n; i++)
        t->vsec[i] = t->north[i] * cos(vs_azimuth) + t->east[i] * sin(vs_azimuth);
    return t;
}

/* Index i of the interval [md[i], md[i+1]] holding md (clamped to 0..n-2). */
static size_t traj_interval(const struct traj *t, double md)
{
    size_t lo = 0, hi = t->n - 1;

    if (t->n < 2)
        return 0;
    /* Binary search for md[lo] <= md < md[lo + 1]. */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (t->md[mid] <= md)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

int traj_at(const struct traj *t, double md, struct traj_point *out)
{
    size_t i;
    double f, dmd, b, w1, w2, v[3], h, dt, dn, de;
    double i1, a1, i2, a2, u1[3], u2[3];

    if (t->n == 0 || !(md >= t->md[0] && md <= t->md[t->n - 1]))
        return -1;
    i = traj_interval(t, md);
    if (md == t->md[i] || t->n == 1) {
        out->md = md;
        out->inc = t->inc[i];
        out->azi = t->azi[i];
        out->tvd = t->tvd[i];
        out->north = t->north[i];
        out->east = t->east[i];
        return 0;
    }
    i1 = t->inc[i];
    a1 = t->azi[i];
    i2 = t->inc[i + 1];
    a2 = t->azi[i + 1];
    dmd = t->md[i + 1] - t->md[i];
    f = (md - t->md[i]) / dmd;
    b = t->dogleg[i + 1];
    /* Direction: the tangent turns at a constant rate in the plane of the
       arc, t(f) = [sin((1-f)b) t1 + sin(f b) t2] / sin b (spherical
       interpolation of the two unit tangents of the minimum-curvature arc). */
    u1[0] = sin(i1) * cos(a1), u1[1] = sin(i1) * sin(a1), u1[2] = cos(i1);
    u2[0] = sin(i2) * cos(a2), u2[1] = sin(i2) * sin(a2), u2[2] = cos(i2);
    if (b < TRAJ_SMALL_DOGLEG || b > ANGLE_PI - TRAJ_SMALL_DOGLEG) {
        w1 = 1 - f;
        w2 = f;
    } else {
        w1 = sin((1 - f) * b) / sin(b);
        w2 = sin(f * b) / sin(b);
    }
    v[0] = w1 * u1[0] + w2 * u2[0];
    v[1] = w1 * u1[1] + w2 * u2[1];
    v[2] = w1 * u1[2] + w2 * u2[2];
    h = sqrt(v[0] * v[0] + v[1] * v[1]);
    out->md = md;
    out->inc = atan2(h, v[2]);
    if (h > 1e-12 * (fabs(v[2]) + h)) {
        out->azi = atan2(v[1], v[0]);
        if (out->azi < 0)
            out->azi += 2 * ANGLE_PI;
    } else {
        out->azi = f < 0.5 ? a1 : a2; /* vertical: the azimuth is undefined */
    }
    /* Position: the sub-arc from station i is itself a minimum-curvature arc
       of length f dmd and dogleg f b. */
    mc_step(f * dmd, i1, a1, out->inc, out->azi, f * b, &dt, &dn, &de);
    out->tvd = t->tvd[i] + dt;
    out->north = t->north[i] + dn;
    out->east = t->east[i] + de;
    return 0;
}

double traj_min_radius(const struct traj *t, double from_md, double to_md, double *at_md)
{
    double best = 0, at = NAN;
    size_t i;

    if (t->n < 2)
        return INFINITY;
    i = traj_interval(t, from_md) + 1;
    for (; i < t->n; i++) {
        if (t->md[i - 1] >= to_md)
            break;
        if (t->md[i] <= from_md)
            continue;
        if (t->dls[i] > best) {
            best = t->dls[i];
            at = t->md[i];
        }
    }
    if (at_md != NULL)
        *at_md = at;
    return best > 0 ? 1.0 / best : INFINITY;
}

const char *const flatten_method_names[] = {
    [FLATTEN_UNROLL] = "unroll", [FLATTEN_CHORD] = "chord",   [FLATTEN_VSEC] = "vsec",
    [FLATTEN_DOGLEG] = "dogleg", [FLATTEN_DOGLEG + 1] = NULL,
};
/* Number of methods (the list without its NULL). */
#define FLATTEN_NMETHODS (sizeof flatten_method_names / sizeof flatten_method_names[0] - 1)

int flatten_method_parse(const char *s, enum flatten_method *m)
{
    int k = names_index(flatten_method_names, FLATTEN_NMETHODS, s);

    if (k >= 0)
        *m = (enum flatten_method)k;
    return k < 0 ? -1 : 0;
}

const char *flatten_method_name(enum flatten_method m)
{
    return (size_t)m < FLATTEN_NMETHODS ? flatten_method_names[m] : "?";
}

void profile_free(struct profile *p)
{
    if (p == NULL)
        return;
    free(p->md);
    free(p);
}

void profile_scale(struct profile *p, double factor)
{
    size_t k;

    p->factor = factor;
    for (k = 0; k < p->n; k++) {
        p->lab_md[k] = (p->md[k] - p->md0) / factor;
        p->lab_tvd[k] = (p->tvd[k] - p->tvd0) / factor;
        p->lab_horiz[k] = (p->horiz[k] - p->horiz0) / factor;
    }
}

double profile_lab_factor(const struct profile *p, double lab_length)
{
    return (p->md[p->n - 1] - p->md0) / lab_length;
}

double profile_min_radius(const struct profile *p, double *at_md)
{
    double best = 0, at = NAN;
    size_t k;

    for (k = 1; k < p->n; k++) {
        double c = fabs(p->inc[k] - p->inc[k - 1]) / (p->md[k] - p->md[k - 1]);
        if (c > best) {
            best = c;
            at = p->md[k];
        }
    }
    if (at_md != NULL)
        *at_md = at;
    return best > 0 ? 1.0 / best : INFINITY;
}

/* The file's TVD minus the computed one at station i (NaN when the file has none). */
static double tvd_correction(const struct traj *t, const struct survey *s, size_t i)
{
    return s->tvd_file[i] - t->tvd[i];
}

/*
 * The points of the section from_md..to_md: its stations, and its ends
 * interpolated on the arc where they fall between stations.  pts and idx
 * (station index, -1 when interpolated) have room for every station of the
 * range plus two.  Returns the number of points.
 */
static size_t section_points(const struct traj *t, double from_md, double to_md, size_t first,
                             size_t last, struct traj_point *pts, long *idx, struct profile *p)
{
    size_t i, np = 0;

    for (i = first; i <= last; i++) {
        if (t->md[i] < from_md - TRAJ_MD_EPS || t->md[i] > to_md + TRAJ_MD_EPS)
            continue;
        if (np == 0 && fabs(t->md[i] - from_md) > TRAJ_MD_EPS) {
            traj_at(t, from_md, &pts[np]);
            idx[np++] = -1;
            p->from_interp = 1;
        }
        traj_at(t, t->md[i], &pts[np]);
        idx[np++] = (long)i;
    }
    if (np == 0) {
        /* The whole section lies inside one interval. */
        traj_at(t, from_md, &pts[np]);
        idx[np++] = -1;
        p->from_interp = 1;
    }
    if (fabs(pts[np - 1].md - to_md) > TRAJ_MD_EPS) {
        traj_at(t, to_md, &pts[np]);
        idx[np++] = -1;
        p->to_interp = 1;
    }
    return np;
}

/* Chord takes the file's TVD when every station of the section has one
   (the thesis spreadsheet used the printed TVD column). */
static int chord_tvd_from_file(const struct traj *t, const struct survey *s,
                               const struct traj_point *pts, const long *idx, size_t np)
{
    size_t k;

    if (s == NULL || s->tvd_file == NULL)
        return 0;
    for (k = 0; k < np; k++) {
        size_t a = idx[k] >= 0 ? (size_t)idx[k] : traj_interval(t, pts[k].md);
        if (!isfinite(s->tvd_file[a]) || (idx[k] < 0 && !isfinite(s->tvd_file[a + 1])))
            return 0;
    }
    return 1;
}

/*
 * The vertical plane that fits the section best: the principal axis of the
 * plan positions (North, East) of its points and of the midpoints of its
 * arcs (least squares), oriented from the first point to the last.  Sets
 * p->plane_azimuth and the largest horizontal distance of the 3D section
 * from that plane (p->lateral_max, at p->lateral_max_md).
 */
static void fit_plane(const struct traj *t, const struct traj_point *pts, size_t np,
                      struct profile *p)
{
    double sn = 0, se = 0, cnn = 0, cee = 0, cne = 0, cn, ce, az = 0;
    size_t k, pass;

    /* Three passes over the same samples: the centroid, the moments, then
       (the axis known) the distances from the plane. */
    for (pass = 0; pass < 3; pass++) {
        for (k = 0; k < 2 * np - 1; k++) {
            struct traj_point q;
            double dn, de;

            if (k % 2 == 0)
                q = pts[k / 2];
            else
                traj_at(t, 0.5 * (pts[k / 2].md + pts[k / 2 + 1].md), &q);
            if (pass == 0) {
                sn += q.north;
                se += q.east;
                continue;
            }
            dn = q.north - sn;
            de = q.east - se;
            if (pass == 1) {
                cnn += dn * dn;
                cee += de * de;
                cne += dn * de;
            } else if (fabs(de * cos(az) - dn * sin(az)) > p->lateral_max || k == 0) {
                p->lateral_max = fabs(de * cos(az) - dn * sin(az));
                p->lateral_max_md = q.md;
            }
        }
        if (pass == 0) {
            sn /= (double)(2 * np - 1);
            se /= (double)(2 * np - 1);
        } else if (pass == 1) {
            cn = pts[np - 1].north - pts[0].north;
            ce = pts[np - 1].east - pts[0].east;
            if (cnn + cee > 1e-18)
                az = 0.5 * atan2(2 * cne, cnn - cee);
            else /* no horizontal extent: the direction of the well, else north */
                az = pts[0].inc > TRAJ_AZI_MIN_INC ? pts[0].azi : 0;
            if (cn * cos(az) + ce * sin(az) < 0)
                az += ANGLE_PI;
            az = fmod(az + 4 * ANGLE_PI, 2 * ANGLE_PI);
        }
    }
    p->plane_azimuth = az;
}

/*
 * The profile's own inclination (p->inc) from the 3D one (p->inc_3d):
 * unroll and chord keep it; vsec takes the inclination of the projected
 * tangent, atan2(sin i cos(a - az), cos i); dogleg turns each interval
 * through its 3D dogleg, with the sign of its inclination change (of the
 * section's net change for an interval that only turns), from the section
 * top's inclination.
 */
static void profile_inclinations(const struct traj_point *pts, size_t np, enum flatten_method m,
                                 double az, struct profile *p)
{
    double net = pts[np - 1].inc - pts[0].inc;
    size_t k;

    for (k = 0; k < np; k++) {
        p->inc_3d[k] = pts[k].inc;
        p->inc[k] = pts[k].inc;
        if (m == FLATTEN_VSEC) {
            p->inc[k] = atan2(sin(pts[k].inc) * cos(pts[k].azi - az), cos(pts[k].inc));
        } else if (m == FLATTEN_DOGLEG && k > 0) {
            double di = pts[k].inc - pts[k - 1].inc;
            double sign = di > TRAJ_MD_EPS ? 1 : di < -TRAJ_MD_EPS ? -1 : net < 0 ? -1 : 1;
            p->inc[k] = p->inc[k - 1] +
                        sign * traj_dogleg(pts[k - 1].inc, pts[k - 1].azi, pts[k].inc, pts[k].azi);
        }
    }
}

/* TVD and horizontal coordinate of each point of p for method m. */
static void profile_positions(const struct traj *t, const struct survey *s,
                              const struct traj_point *pts, const long *idx, double az,
                              enum flatten_method m, struct profile *p)
{
    size_t k;

    for (k = 0; k < p->n; k++) {
        double dmd = k > 0 ? p->md[k] - p->md[k - 1] : 0;

        if (m == FLATTEN_VSEC) {
            /* Projection on the vertical-section azimuth. */
            p->tvd[k] = pts[k].tvd;
            p->horiz[k] = pts[k].north * cos(az) + pts[k].east * sin(az);
        } else if (k == 0) {
            p->tvd[0] = pts[0].tvd;
            p->horiz[0] = hypot(pts[0].north, pts[0].east);
        } else if (m != FLATTEN_CHORD) {
            /* unroll, dogleg: a planar arc of length dmd from inc1 to inc2,
               dTVD = dmd (sin i2 - sin i1)/(i2 - i1) = dmd cos(im) sinc(di/2),
               dH = dmd (cos i1 - cos i2)/(i2 - i1) = dmd sin(im) sinc(di/2). */
            double di = p->inc[k] - p->inc[k - 1], im = 0.5 * (p->inc[k] + p->inc[k - 1]);
            double sc = sinc(0.5 * di);
            p->tvd[k] = p->tvd[k - 1] + dmd * cos(im) * sc;
            p->horiz[k] = p->horiz[k - 1] + dmd * sin(im) * sc;
        }
        if (m == FLATTEN_CHORD) {
            if (!p->tvd_from_file) {
                p->tvd[k] = pts[k].tvd;
            } else if (idx[k] >= 0) {
                p->tvd[k] = s->tvd_file[idx[k]];
            } else {
                /* Between stations: computed TVD plus the file's offset,
                   interpolated linearly in MD. */
                size_t a = traj_interval(t, pts[k].md);
                double f = (pts[k].md - t->md[a]) / (t->md[a + 1] - t->md[a]);
                p->tvd[k] = pts[k].tvd + (1 - f) * tvd_correction(t, s, a) +
                            f * tvd_correction(t, s, a + 1);
            }
            if (k > 0) {
                /* The spreadsheet's Delta Horizon = sqrt(dMD^2 - dTVD^2). */
                double dt = p->tvd[k] - p->tvd[k - 1], h2 = dmd * dmd - dt * dt;
                p->horiz[k] = p->horiz[k - 1] + (h2 > 0 ? sqrt(h2) : 0);
            }
        }
    }
}

/* Departure from 2D: TVD difference to the 3D trajectory, azimuth range,
   total 3D dogleg and the profile's own bending. */
static void profile_departure(const struct traj_point *pts, struct profile *p)
{
    double azu, azmin, azmax, prev_azi;
    size_t k;

    azu = azmin = azmax = prev_azi = pts[0].azi;
    for (k = 0; k < p->n; k++) {
        double dev = fabs(p->tvd[k] - pts[k].tvd);
        if (k == 0 || dev > p->max_tvd_dev) {
            p->max_tvd_dev = dev;
            p->max_tvd_dev_md = p->md[k];
        }
        if (k == 0)
            continue;
        p->dogleg_total += traj_dogleg(pts[k - 1].inc, pts[k - 1].azi, pts[k].inc, pts[k].azi);
        p->inc_travel += fabs(p->inc[k] - p->inc[k - 1]);
        if (fmin(pts[k].inc, pts[k - 1].inc) >= TRAJ_AZI_MIN_INC) {
            azu += traj_wrap_azi(pts[k].azi, prev_azi);
            if (azu < azmin)
                azmin = azu;
            if (azu > azmax)
                azmax = azu;
        }
        prev_azi = pts[k].azi;
    }
    p->azimuth_change = azmax - azmin;
    p->net_azimuth_change = azu - pts[0].azi;
}

/* Check the range of a section and clamp it to the survey; 0 or -1 with d set. */
static int section_range(const struct traj *t, const char *file, double *from_md, double *to_md,
                         struct diag *d)
{
    if (t->n < 2)
        return diag_set(d, EXIT_BAD_INPUT, file, 0, 0, "the survey has fewer than two stations");
    if (!isfinite(*from_md))
        *from_md = t->md[0];
    if (!isfinite(*to_md))
        *to_md = t->md[t->n - 1];
    if (*from_md < t->md[0] - TRAJ_MD_EPS || *to_md > t->md[t->n - 1] + TRAJ_MD_EPS)
        return diag_set(d, EXIT_BAD_INPUT, file, 0, 0,
                        "section %g..%g m is outside the survey (MD %g..%g m)", *from_md, *to_md,
                        t->md[0], t->md[t->n - 1]);
    if (!(*to_md > *from_md))
        return diag_set(d, EXIT_BAD_INPUT, file, 0, 0,
                        "section end %g m must be deeper than its start %g m", *to_md, *from_md);
    if (*from_md < t->md[0])
        *from_md = t->md[0];
    if (*to_md > t->md[t->n - 1])
        *to_md = t->md[t->n - 1];
    return 0;
}

struct profile *profile_flatten(const struct traj *t, const struct survey *s, double from_md,
                                double to_md, enum flatten_method m, struct diag *d)
{
    struct profile *p;
    struct traj_point *pts;
    long *idx; /* station index of each point, or -1 when interpolated */
    size_t first, last, np, k, cap;
    double *block, az;
    const char *file = s ? s->file : NULL;

    if (section_range(t, file, &from_md, &to_md, d) != 0)
        return NULL;
    /* The stations in [from, to] (candidates first..last), plus the two ends. */
    first = traj_interval(t, from_md);
    last = traj_interval(t, to_md) + 1;
    if (last > t->n - 1)
        last = t->n - 1;
    cap = last - first + 1 + 2;
    pts = malloc(cap * sizeof *pts);
    idx = malloc(cap * sizeof *idx);
    p = calloc(1, sizeof *p);
    block = malloc(PROFILE_NARRAYS * cap * sizeof *block);
    if (pts == NULL || idx == NULL || p == NULL || block == NULL) {
        free(pts);
        free(idx);
        free(p);
        free(block);
        return diag_set(d, EXIT_SYSTEM, file, 0, 0, "out of memory"), NULL;
    }
    np = section_points(t, from_md, to_md, first, last, pts, idx, p);
    p->n = np;
    p->method = m;
    p->md = block;
    p->inc = block + np;
    p->tvd = block + 2 * np;
    p->horiz = block + 3 * np;
    p->lab_md = block + 4 * np;
    p->lab_tvd = block + 5 * np;
    p->lab_horiz = block + 6 * np;
    p->inc_3d = block + 7 * np;
    for (k = 0; k < np; k++)
        p->md[k] = pts[k].md;
    fit_plane(t, pts, np, p);
    az = t->vs_given ? t->vs_azimuth : p->plane_azimuth;
    p->vs_azimuth = m == FLATTEN_VSEC ? az : NAN;
    p->tvd_from_file = m == FLATTEN_CHORD && chord_tvd_from_file(t, s, pts, idx, np);
    profile_inclinations(pts, np, m, az, p);
    profile_positions(t, s, pts, idx, az, m, p);
    p->md0 = p->md[0];
    p->tvd0 = p->tvd[0];
    p->horiz0 = p->horiz[0];
    profile_departure(pts, p);
    profile_scale(p, 1.0);
    free(pts);
    free(idx);
    return p;
}
