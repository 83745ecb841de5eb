/* Petrel/ResInsight deviation files: reading, and minimum curvature inverted. */
#include "devfile.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "angle.h"
#include "units.h"

/* A chord may exceed its MD interval by this fraction (rounding in the file). */
#define DEVFILE_CHORD_TOL 1e-9
/* Intervals after the first used to find the first tangent's roll. */
#define DEVFILE_FIT_INTERVALS 64
/* Roll angles tried before refining the best one. */
#define DEVFILE_ROLL_STEPS 720
/* Most columns on one data row. */
#define DEVFILE_MAX_COLS 32

/* ---- minimum curvature, inverted ---- */

/* Half the dogleg of an arc whose chord is r times its length: sin(h)/h = r, h in [0, pi/2]. */
static double half_dogleg(double r)
{
    double lo = 0, hi = ANGLE_PI / 2;
    int k;

    if (r >= 1)
        return 0;
    for (k = 0; k < 80; k++) {
        double mid = 0.5 * (lo + hi);
        if (sin(mid) / mid > r)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* t <- the reflection of t about the unit chord c: the tangent at the arc's far end. */
static void reflect(double t[3], const double c[3])
{
    double k = 2 * dot(t, c);
    int j;

    for (j = 0; j < 3; j++)
        t[j] = k * c[j] - t[j];
}

/* The first tangent for roll phi about chord c0 with half-angle h0; u, v span the normal plane. */
static void first_tangent(double phi, double h0, const double c0[3], const double u[3],
                          const double v[3], double t[3])
{
    int j;

    for (j = 0; j < 3; j++)
        t[j] = cos(h0) * c0[j] + sin(h0) * (cos(phi) * u[j] + sin(phi) * v[j]);
}

/* Misfit of roll phi: each later interval's chord/tangent angle against its dogleg. */
static double roll_cost(double phi, size_t m, const double *c, const double *h, const double u[3],
                        const double v[3])
{
    double t[3], cost = 0;
    size_t i;

    first_tangent(phi, h[0], c, u, v, t);
    for (i = 1; i < m; i++) {
        double e;
        reflect(t, &c[3 * (i - 1)]);
        e = dot(t, &c[3 * i]) - cos(h[i]);
        cost += e * e;
    }
    return cost;
}

/* The roll of the first tangent that best fits the later intervals. */
static double best_roll(size_t m, const double *c, const double *h, const double u[3],
                        const double v[3])
{
    double best = 0, bc = HUGE_VAL, lo, hi, step = 2 * ANGLE_PI / DEVFILE_ROLL_STEPS;
    const double g = 0.5 * (sqrt(5.0) - 1);
    int k;

    for (k = 0; k < DEVFILE_ROLL_STEPS; k++) {
        double cst = roll_cost(k * step, m, c, h, u, v);
        if (cst < bc) {
            bc = cst;
            best = k * step;
        }
    }
    /* Golden-section refinement inside the best step's neighbours. */
    lo = best - step;
    hi = best + step;
    for (k = 0; k < 100; k++) {
        double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
        if (roll_cost(a, m, c, h, u, v) < roll_cost(b, m, c, h, u, v))
            hi = b;
        else
            lo = a;
    }
    return 0.5 * (lo + hi);
}

/* u, v: an orthonormal pair normal to unit c, u towards "down" (the vertical plane). */
static void normal_pair(const double c[3], double u[3], double v[3])
{
    double down[3] = {0, 0, 1}, k, len;
    int j;

    if (fabs(c[2]) > 1 - 1e-12) {
        down[0] = 1; /* a vertical chord: any horizontal direction */
        down[2] = 0;
    }
    k = dot(down, c);
    for (j = 0; j < 3; j++)
        u[j] = down[j] - k * c[j];
    len = sqrt(dot(u, u));
    for (j = 0; j < 3; j++)
        u[j] /= len;
    v[0] = c[1] * u[2] - c[2] * u[1];
    v[1] = c[2] * u[0] - c[0] * u[2];
    v[2] = c[0] * u[1] - c[1] * u[0];
}

int devfile_invert(size_t n, const double *md, const double *north, const double *east,
                   const double *tvd, double *inc, double *azi, size_t *bad)
{
    double *c = malloc(3 * (n - 1) * sizeof *c), *h = malloc((n - 1) * sizeof *h);
    double u[3], v[3], t[3], phi;
    size_t i, m;

    if (c == NULL || h == NULL) {
        free(c);
        free(h);
        *bad = (size_t)-1;
        return -1;
    }
    for (i = 0; i + 1 < n; i++) {
        double d[3] = {north[i + 1] - north[i], east[i + 1] - east[i], tvd[i + 1] - tvd[i]};
        double len = sqrt(dot(d, d)), dmd = md[i + 1] - md[i], r = len / dmd;
        int j;
        if (!(r <= 1 + DEVFILE_CHORD_TOL) || !(r >= 2 / ANGLE_PI) || len == 0) {
            free(c);
            free(h);
            *bad = i + 1;
            return -1;
        }
        for (j = 0; j < 3; j++)
            c[3 * i + j] = d[j] / len;
        h[i] = half_dogleg(r);
    }
    normal_pair(c, u, v);
    m = n - 1 < DEVFILE_FIT_INTERVALS + 1 ? n - 1 : DEVFILE_FIT_INTERVALS + 1;
    /* Two points: the arc in the vertical plane, building (roll 0: the first tangent
       steeper than the chord). */
    phi = m > 1 ? best_roll(m, c, h, u, v) : 0;
    first_tangent(phi, h[0], c, u, v, t);
    for (i = 0; i < n; i++) {
        double a;
        if (i > 0)
            reflect(t, &c[3 * (i - 1)]);
        inc[i] = acos(t[2] > 1 ? 1 : t[2] < -1 ? -1 : t[2]);
        a = atan2(t[1], t[0]);
        azi[i] = a < 0 ? a + 2 * ANGLE_PI : a;
        if (azi[i] >= 2 * ANGLE_PI)
            azi[i] = 0;
    }
    free(c);
    free(h);
    return 0;
}

/* ---- the file ---- */

/* Columns of a .dev file. */
enum { D_X, D_Y, D_TVD, D_MD, D_COUNT };

/* The points of the well being read. */
struct devpts {
    size_t n, cap;
    double *v[D_COUNT];
    int *line;
};

static void devpts_free(struct devpts *p)
{
    int k;

    for (k = 0; k < D_COUNT; k++)
        free(p->v[k]);
    free(p->line);
    memset(p, 0, sizeof *p);
}

/* Append one point; -1 when out of memory. */
static int devpts_push(struct devpts *p, const double v[D_COUNT], int line)
{
    int k;

    if (p->n == p->cap) {
        size_t ncap = p->cap ? 2 * p->cap : 64;
        int *l;
        for (k = 0; k < D_COUNT; k++) {
            double *q = realloc(p->v[k], ncap * sizeof *q);
            if (q == NULL)
                return -1;
            p->v[k] = q;
        }
        l = realloc(p->line, ncap * sizeof *l);
        if (l == NULL)
            return -1;
        p->line = l;
        p->cap = ncap;
    }
    for (k = 0; k < D_COUNT; k++)
        p->v[k][p->n] = v[k];
    p->line[p->n++] = line;
    return 0;
}

/* Case-insensitive equality of a and b. */
static int same_text(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b))
            return 0;
    return *a == *b;
}

/* Split line (modified) into at most DEVFILE_MAX_COLS blank-separated tokens. */
static int split(char *line, char **tok, int *col, char *base)
{
    int n = 0;
    char *p = line;

    while (*p && n < DEVFILE_MAX_COLS) {
        while (*p == ' ' || *p == '\t' || *p == ',')
            p++;
        if (*p == '\0')
            break;
        tok[n] = p;
        col[n++] = (int)(p - base) + 1;
        while (*p && *p != ' ' && *p != '\t' && *p != ',')
            p++;
        if (*p)
            *p++ = '\0';
    }
    return n;
}

/* A '#' line naming X, Y, TVD (or Z) and MD sets the columns; *zup when Z is elevation. */
static void header_columns(char *text, int col[D_COUNT], int *zup)
{
    char *tok[DEVFILE_MAX_COLS];
    int tc[DEVFILE_MAX_COLS], n, k, c[D_COUNT] = {-1, -1, -1, -1}, z = 0;

    n = split(text, tok, tc, text);
    for (k = 0; k < n; k++) {
        if (same_text(tok[k], "x"))
            c[D_X] = k;
        else if (same_text(tok[k], "y"))
            c[D_Y] = k;
        else if (same_text(tok[k], "md"))
            c[D_MD] = k;
        else if (same_text(tok[k], "tvd") || same_text(tok[k], "tvdmsl") ||
                 same_text(tok[k], "tvdss"))
            c[D_TVD] = k;
        else if (same_text(tok[k], "z") && c[D_TVD] < 0) {
            c[D_TVD] = k;
            z = 1;
        }
    }
    if (c[D_X] >= 0 && c[D_Y] >= 0 && c[D_TVD] >= 0 && c[D_MD] >= 0) {
        memcpy(col, c, sizeof c);
        *zup = z;
    }
}

/* Reader state over one buffer. */
struct devrd {
    const char *name;
    struct diag *d;
    const char *want;
    char well[128];
    int col[D_COUNT], zup;
    double f; /* length unit factor */
    struct devpts pts;
    int done, nwells;
};

/* One data row: numbers in the named columns, or -999 ending the well; 0 or -1 with d set. */
static int data_row(struct devrd *r, char *text, char *base, int line)
{
    char *tok[DEVFILE_MAX_COLS], *end;
    int tc[DEVFILE_MAX_COLS], n, k, need = 0;
    double v[D_COUNT];

    n = split(text, tok, tc, base);
    if (n > 0 && strtod(tok[0], &end) == -999 && *end == '\0')
        return 1; /* end of well */
    for (k = 0; k < D_COUNT; k++)
        if (r->col[k] + 1 > need)
            need = r->col[k] + 1;
    if (n < need)
        return diag_set(r->d, EXIT_BAD_INPUT, r->name, line, n > 0 ? tc[n - 1] : 1,
                        "a point needs %d columns (X Y TVD MD), got %d", need, n);
    for (k = 0; k < D_COUNT; k++) {
        const char *t = tok[r->col[k]];
        errno = 0;
        v[k] = strtod(t, &end);
        if (end == t || *end != '\0' || !isfinite(v[k]) || errno == ERANGE)
            return diag_set(r->d, EXIT_BAD_INPUT, r->name, line, tc[r->col[k]],
                            "%s must be a finite number, got '%.40s'",
                            (const char *[]){"X", "Y", "TVD", "MD"}[k], t);
        v[k] *= r->f;
    }
    if (r->zup)
        v[D_TVD] = -v[D_TVD];
    if (r->pts.n > 0 && !(v[D_MD] > r->pts.v[D_MD][r->pts.n - 1]))
        return diag_set(r->d, EXIT_BAD_INPUT, r->name, line, tc[r->col[D_MD]],
                        "MD must increase, got %s after %g (line %d)", tok[r->col[D_MD]],
                        r->pts.v[D_MD][r->pts.n - 1] / r->f, r->pts.line[r->pts.n - 1]);
    if (devpts_push(&r->pts, v, line) != 0)
        return diag_set(r->d, EXIT_SYSTEM, r->name, 0, 0, "out of memory");
    return 0;
}

/* The well just ended (-999 or end of file): keep it when selected, else forget it. */
static void end_well(struct devrd *r)
{
    if (r->pts.n == 0 && r->well[0] == '\0')
        return;
    r->nwells++;
    if (r->want == NULL || strcmp(r->want, r->well) == 0)
        r->done = 1;
    else
        devpts_free(&r->pts);
}

/* Walk every line of buf; 0, or -1 with d set. */
static int dev_lines(struct devrd *r, char *buf, size_t len)
{
    size_t at = 0;
    int line = 0, rc;

    while (at < len && !r->done) {
        char *s = buf + at, *e = memchr(s, '\n', len - at), *p;
        size_t l = e ? (size_t)(e - s) : len - at;
        at += l + 1;
        line++;
        if (memchr(s, '\0', l) != NULL)
            return diag_set(r->d, EXIT_BAD_INPUT, r->name, line, (int)strlen(s) + 1,
                            "NUL byte in a .dev file");
        s[l] = '\0';
        if (l > 0 && s[l - 1] == '\r')
            s[l - 1] = '\0';
        for (p = s; *p == ' ' || *p == '\t'; p++)
            ;
        if (*p == '\0')
            continue;
        if (*p == '#') {
            header_columns(p + 1, r->col, &r->zup);
            continue;
        }
        if (strncmp(p, "WELLNAME", 8) == 0) {
            char *q = p + 8, *end;
            end_well(r);
            if (r->done)
                break;
            q += strspn(q, " \t:");
            q += *q == '\'' || *q == '"';
            end = q + strlen(q);
            while (end > q && (end[-1] == ' ' || end[-1] == '\'' || end[-1] == '"'))
                end--;
            snprintf(r->well, sizeof r->well, "%.*s", (int)(end - q), q);
            continue;
        }
        rc = data_row(r, p, s, line);
        if (rc < 0)
            return -1;
        if (rc > 0) {
            end_well(r);
            r->well[0] = '\0';
        }
    }
    if (!r->done)
        end_well(r);
    return 0;
}

/* Positions to a survey: invert, then tie in at the first point. */
static struct survey *dev_survey(struct devrd *r, const struct survey_opts *opt)
{
    struct devpts *p = &r->pts;
    struct survey_stations st;
    struct survey *s = NULL;
    double *north = malloc(p->n * sizeof *north), *east = malloc(p->n * sizeof *east);
    double *inc = malloc(p->n * sizeof *inc), *azi = malloc(p->n * sizeof *azi);
    size_t i, bad;

    if (north == NULL || east == NULL || inc == NULL || azi == NULL) {
        diag_set(r->d, EXIT_SYSTEM, r->name, 0, 0, "out of memory");
        goto done;
    }
    for (i = 0; i < p->n; i++) {
        north[i] = p->v[D_Y][i] - p->v[D_Y][0];
        east[i] = p->v[D_X][i] - p->v[D_X][0];
    }
    if (devfile_invert(p->n, p->v[D_MD], north, east, p->v[D_TVD], inc, azi, &bad) != 0) {
        if (bad == (size_t)-1)
            diag_set(r->d, EXIT_SYSTEM, r->name, 0, 0, "out of memory");
        else
            diag_set(r->d, EXIT_BAD_INPUT, r->name, p->line[bad], 0,
                     "this point is %s the previous one than minimum curvature allows "
                     "over %g m of MD",
                     p->v[D_MD][bad] - p->v[D_MD][bad - 1] <= 0 ? "no further from" : "further from",
                     p->v[D_MD][bad] - p->v[D_MD][bad - 1]);
        goto done;
    }
    memset(&st, 0, sizeof st);
    st.file = r->name;
    st.n = p->n;
    st.md = p->v[D_MD];
    st.inc = inc;
    st.azi = azi;
    st.tvd = p->v[D_TVD];
    st.north = north;
    st.east = east;
    st.line = p->line;
    st.azi_ref = SURVEY_AZI_GRID;
    st.azi_what = "X/Y grid";
    s = survey_from_stations(&st, opt, r->d);
    if (s != NULL) {
        s->has_grid = 1;
        s->grid_north = p->v[D_Y][0];
        s->grid_east = p->v[D_X][0];
    }
done:
    free(north);
    free(east);
    free(inc);
    free(azi);
    return s;
}

struct survey *devfile_parse(const char *buf, size_t len, const char *name,
                             const struct survey_opts *opt, struct diag *d)
{
    struct devrd r;
    struct survey *s = NULL;
    char *copy;

    memset(&r, 0, sizeof r);
    r.name = name;
    r.d = d;
    r.want = opt ? opt->trajectory : NULL;
    r.col[D_X] = 0, r.col[D_Y] = 1, r.col[D_TVD] = 2, r.col[D_MD] = 3;
    if (units_factor(UNIT_LENGTH, opt && opt->md_unit ? opt->md_unit : "m", &r.f) != 0)
        return diag_set(d, EXIT_BAD_INPUT, name, 0, 0, "unknown length unit '%s' (accepted: %s)",
                        opt->md_unit, units_accepted(UNIT_LENGTH)),
               NULL;
    if (len > DEVFILE_MAX_BYTES)
        return diag_set(d, EXIT_BAD_INPUT, name, 0, 0, "file is larger than %u bytes",
                        DEVFILE_MAX_BYTES),
               NULL;
    copy = malloc(len + 1);
    if (copy == NULL)
        return diag_set(d, EXIT_SYSTEM, name, 0, 0, "out of memory"), NULL;
    memcpy(copy, buf, len);
    copy[len] = '\0';
    if (dev_lines(&r, copy, len) == 0) {
        if (!r.done && r.want != NULL)
            diag_set(d, EXIT_BAD_INPUT, name, 0, 0, "no well named '%s' in the file", r.want);
        else if (r.pts.n < 2)
            diag_set(d, EXIT_BAD_INPUT, name, 0, 0,
                     "a survey needs at least two points, got %zu", r.pts.n);
        else
            s = dev_survey(&r, opt);
    }
    devpts_free(&r.pts);
    free(copy);
    return s;
}

struct survey *devfile_read(const char *path, const struct survey_opts *opt, struct diag *d)
{
    FILE *fp = fopen(path, "rb");
    char *buf = NULL;
    size_t len = 0, cap = 0, got;
    struct survey *s;

    if (fp == NULL)
        return diag_set(d, EXIT_BAD_INPUT, path, 0, 0, "cannot open: %s", strerror(errno)), NULL;
    do {
        if (len == cap) {
            char *p;
            cap = cap ? 2 * cap : 65536;
            if (cap > DEVFILE_MAX_BYTES + 1)
                cap = DEVFILE_MAX_BYTES + 1;
            p = len == cap ? NULL : realloc(buf, cap);
            if (p == NULL) {
                free(buf);
                fclose(fp);
                return diag_set(d, len == cap ? EXIT_BAD_INPUT : EXIT_SYSTEM, path, 0, 0,
                                len == cap ? "file is larger than %u bytes" : "out of memory",
                                DEVFILE_MAX_BYTES),
                       NULL;
            }
            buf = p;
        }
        got = fread(buf + len, 1, cap - len, fp);
        len += got;
    } while (got > 0);
    if (ferror(fp)) {
        int e = errno;
        free(buf);
        fclose(fp);
        return diag_set(d, EXIT_BAD_INPUT, path, 0, 0, "cannot read: %s", strerror(e)), NULL;
    }
    fclose(fp);
    s = devfile_parse(buf ? buf : "", len, path, opt, d);
    free(buf);
    return s;
}
