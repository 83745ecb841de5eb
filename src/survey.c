/* Directional surveys: reading, validation and tie-in. */
#include "survey.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csvread.h"
#include "units.h"

#define PI 3.14159265358979323846

/* Whether cell is a number that strtod reads whole but that is NaN, infinite or overflows. */
static int looks_non_finite(const char *cell)
{
    char *end;
    double x;

    errno = 0;
    x = strtod(cell, &end);
    return end != cell && *end == '\0' && (!isfinite(x) || errno == ERANGE);
}

/* Accepted header names (after csv_header_split: lowercase, unit removed). */
static const char *const md_names[] = {"md", "depth md", "measured depth", "md depth", NULL};
static const char *const inc_names[] = {"inc", "incl", "incli", "inclination", NULL};
static const char *const azi_names[] = {"azi", "az", "azim", "azimuth", NULL};
static const char *const tvd_names[] = {"tvd", "depth tvd", "true vertical depth", "tvd depth",
                                        NULL};
static const char *const north_names[] = {"north", "n/s", "ns", "n", "northing", "+n/-s", NULL};
static const char *const east_names[] = {"east", "e/w", "ew", "e", "easting", "+e/-w", NULL};

enum { C_MD, C_INC, C_AZI, C_TVD, C_NORTH, C_EAST, C_COUNT };

static const struct {
    const char *what; /* in messages */
    const char *const *names;
    int required;
} col_defs[C_COUNT] = {
    {"measured depth", md_names, 1}, {"inclination", inc_names, 1}, {"azimuth", azi_names, 1},
    {"tvd", tvd_names, 0},           {"north", north_names, 0},     {"east", east_names, 0},
};

void survey_free(struct survey *s)
{
    if (s == NULL)
        return;
    free(s->md);
    free(s->inc);
    free(s->azi);
    free(s->line);
    free(s->tvd_file);
    free(s->north_file);
    free(s->east_file);
    free(s);
}

/* A survey with room for cap stations (file columns only when asked); NULL when out of memory. */
static struct survey *survey_new(size_t cap, int tvd, int north, int east)
{
    struct survey *s = calloc(1, sizeof *s);

    if (cap == 0)
        cap = 1;
    if (s == NULL)
        return NULL;
    s->md = malloc(cap * sizeof *s->md);
    s->inc = malloc(cap * sizeof *s->inc);
    s->azi = malloc(cap * sizeof *s->azi);
    s->line = calloc(cap, sizeof *s->line);
    if (tvd)
        s->tvd_file = malloc(cap * sizeof *s->tvd_file);
    if (north)
        s->north_file = malloc(cap * sizeof *s->north_file);
    if (east)
        s->east_file = malloc(cap * sizeof *s->east_file);
    if (s->md == NULL || s->inc == NULL || s->azi == NULL || s->line == NULL ||
        (tvd && s->tvd_file == NULL) || (north && s->north_file == NULL) ||
        (east && s->east_file == NULL)) {
        survey_free(s);
        return NULL;
    }
    snprintf(s->md_unit, sizeof s->md_unit, "m");
    return s;
}

/* Error collection for one read: the first error goes to d, all to the list. */
struct errs {
    struct diag *d;
    struct survey_errlist *list;
    size_t count;
};

/* Record the error just written to tmp; returns 1 when reading should stop. */
static int errs_add(struct errs *e, const struct diag *tmp)
{
    if (e->count == 0 && e->d != NULL)
        *e->d = *tmp;
    e->count++;
    if (e->list == NULL)
        return 1;
    if (e->list->n < SURVEY_MAX_ERRORS)
        e->list->e[e->list->n++] = *tmp;
    else
        e->list->dropped++;
    return 0;
}

/* Append "name (a, b, c)" lists of accepted names to buf. */
static size_t list_names(char *buf, size_t n, const char *const *names)
{
    size_t len = 0, k;

    for (k = 0; names[k] != NULL && len < n; k++)
        len += (size_t)snprintf(buf + len, n - len, "%s%s", k ? ", " : "", names[k]);
    return len < n ? len : n;
}

/* Check the header: find every column, report missing or duplicated ones. */
static int find_columns(const struct csv *c, int col[C_COUNT], char unit[C_COUNT][64],
                        struct diag *d)
{
    char missing[512] = "", accepted[1024] = "", seen[1024] = "";
    size_t lm = 0, la = 0, ls = 0;
    int i, nmiss = 0, dup;

    for (i = 0; i < C_COUNT; i++) {
        unit[i][0] = '\0';
        col[i] = csv_find(c, col_defs[i].names, unit[i], sizeof unit[i], &dup);
        if (col[i] >= 0 && dup >= 0)
            return csv_error(c, (size_t)-1, dup, d, EXIT_BAD_INPUT,
                             "two %s columns: '%s' (column %d) and '%s' (column %d)",
                             col_defs[i].what, c->header.cell[col[i]], col[i] + 1,
                             c->header.cell[dup], dup + 1);
        if (col[i] < 0 && col_defs[i].required) {
            if (nmiss > 0 && lm < sizeof missing)
                lm += (size_t)snprintf(missing + lm, sizeof missing - lm, ", ");
            if (lm < sizeof missing)
                lm += (size_t)snprintf(missing + lm, sizeof missing - lm, "%s", col_defs[i].what);
            if (nmiss > 0 && la < sizeof accepted)
                la += (size_t)snprintf(accepted + la, sizeof accepted - la, "; ");
            if (la < sizeof accepted)
                la += list_names(accepted + la, sizeof accepted - la, col_defs[i].names);
            nmiss++;
        }
    }
    if (nmiss == 0)
        return 0;
    for (i = 0; i < c->header.ncell && ls < sizeof seen; i++)
        ls += (size_t)snprintf(seen + ls, sizeof seen - ls, "%s'%s'", i ? ", " : "",
                               c->header.cell[i]);
    return csv_error(c, (size_t)-1, -1, d, EXIT_BAD_INPUT,
                     "missing column%s: %s (accepted names: %s); columns seen: %s",
                     nmiss > 1 ? "s" : "", missing, accepted, seen);
}

/* Resolve the unit of column i into an SI factor; returns 0 or -1 with d set. */
static int column_factor(const struct csv *c, int col, const char *unit, enum unit_kind kind,
                         const char *fallback, double *factor, struct diag *d)
{
    if (unit[0] == '\0') {
        if (fallback != NULL)
            return units_factor(kind, fallback, factor) == 0 ? 0 : -1;
        *factor = kind == UNIT_ANGLE ? PI / 180.0 : 1.0;
        return 0;
    }
    if (units_factor(kind, unit, factor) != 0)
        return csv_error(c, (size_t)-1, col, d, EXIT_BAD_INPUT,
                         "unknown %s unit '%s' in column '%s' (accepted: %s)",
                         kind == UNIT_ANGLE ? "angle" : "length", unit, c->header.cell[col],
                         units_accepted(kind));
    return 0;
}

/* Build a survey from a split table. */
static struct survey *survey_from_csv(const struct csv *c, const struct survey_opts *opt,
                                      struct diag *d)
{
    struct survey_errlist *list = opt ? opt->errors : NULL;
    struct errs e = {d, list, 0};
    struct diag tmp;
    char unit[C_COUNT][64];
    int col[C_COUNT], i, have_prev = 0;
    double f[C_COUNT], prev_md = 0;
    const char *md_unit = opt && opt->md_unit ? opt->md_unit : NULL;
    size_t r, prev_row = 0;
    struct survey *s;

    if (list != NULL) {
        list->n = 0;
        list->dropped = 0;
    }
    if (find_columns(c, col, unit, d) != 0)
        return NULL;
    /* Units: MD from its header, else the option, else metres. */
    if (md_unit != NULL) {
        double fo;
        if (units_factor(UNIT_LENGTH, md_unit, &fo) != 0) {
            diag_set(d, EXIT_BAD_INPUT, c->name, 0, 0, "unknown length unit '%s' (accepted: %s)",
                     md_unit, units_accepted(UNIT_LENGTH));
            return NULL;
        }
        if (unit[C_MD][0] != '\0' && units_factor(UNIT_LENGTH, unit[C_MD], &f[C_MD]) == 0 &&
            f[C_MD] != fo) {
            csv_error(c, (size_t)-1, col[C_MD], d, EXIT_BAD_INPUT,
                      "measured depth unit given as '%s', but column '%s' is in '%s'", md_unit,
                      c->header.cell[col[C_MD]], unit[C_MD]);
            return NULL;
        }
    }
    if (column_factor(c, col[C_MD], unit[C_MD], UNIT_LENGTH, md_unit ? md_unit : "m", &f[C_MD],
                      d) != 0)
        return NULL;
    for (i = C_INC; i < C_COUNT; i++) {
        int angle = i == C_INC || i == C_AZI;
        if (col[i] < 0)
            continue;
        if (column_factor(c, col[i], unit[i], angle ? UNIT_ANGLE : UNIT_LENGTH,
                          angle ? NULL
                                : (unit[C_MD][0] ? unit[C_MD]
                                   : md_unit     ? md_unit
                                                 : "m"),
                          &f[i], d) != 0)
            return NULL;
    }

    s = survey_new(c->nrows, col[C_TVD] >= 0, col[C_NORTH] >= 0, col[C_EAST] >= 0);
    if (s == NULL) {
        diag_set(d, EXIT_SYSTEM, c->name, 0, 0, "out of memory");
        return NULL;
    }
    snprintf(s->file, sizeof s->file, "%s", c->name);
    snprintf(s->md_unit, sizeof s->md_unit, "%.15s",
             unit[C_MD][0] ? unit[C_MD]
             : md_unit     ? md_unit
                           : "m");
    s->md_col = col[C_MD] + 1;

    for (r = 0; r < c->nrows; r++) {
        double v[C_COUNT];
        int ok[C_COUNT], rc, bad = 0;
        const char *mdtext = csv_cell(c, r, col[C_MD]);
        char at[96] = "";

        for (i = 0; i < C_COUNT; i++) {
            const char *what = col_defs[i].what;
            v[i] = NAN;
            ok[i] = 0;
            if (col[i] < 0)
                continue;
            rc = csv_number(c, r, col[i], &v[i]);
            if (rc == 0) {
                v[i] *= f[i];
                ok[i] = 1;
                continue;
            }
            if (rc > 0 && !col_defs[i].required)
                continue; /* a blank TVD/N/E cell is allowed */
            bad = 1;
            at[0] = '\0';
            if (i != C_MD && ok[C_MD])
                snprintf(at, sizeof at, " at MD %s %s", mdtext, s->md_unit);
            if (rc > 0)
                csv_error(c, r, col[i], &tmp, EXIT_BAD_INPUT, "%s is missing%s", what, at);
            else if (looks_non_finite(csv_cell(c, r, col[i])))
                csv_error(c, r, col[i], &tmp, EXIT_BAD_INPUT,
                          "%s must be a finite number, got '%s'%s", what, csv_cell(c, r, col[i]),
                          at);
            else
                csv_error(c, r, col[i], &tmp, EXIT_BAD_INPUT, "%s must be a number, got '%s'%s",
                          what, csv_cell(c, r, col[i]), at);
            if (errs_add(&e, &tmp))
                goto fail;
        }
        if (ok[C_MD]) {
            snprintf(at, sizeof at, " at MD %s %s", mdtext, s->md_unit);
            if (v[C_MD] < 0) {
                csv_error(c, r, col[C_MD], &tmp, EXIT_BAD_INPUT,
                          "measured depth must not be negative, got '%s'", mdtext);
                bad = 1;
                if (errs_add(&e, &tmp))
                    goto fail;
            } else if (have_prev && !(v[C_MD] > prev_md)) {
                csv_error(c, r, col[C_MD], &tmp, EXIT_BAD_INPUT,
                          "measured depth must increase, got '%s' after '%s' (line %d)", mdtext,
                          csv_cell(c, prev_row, col[C_MD]), c->rows[prev_row].line);
                bad = 1;
                if (errs_add(&e, &tmp))
                    goto fail;
            }
            if (v[C_MD] >= 0) {
                have_prev = 1;
                prev_md = v[C_MD];
                prev_row = r;
            }
        }
        if (ok[C_INC] && !(v[C_INC] >= 0 && v[C_INC] <= PI)) {
            csv_error(c, r, col[C_INC], &tmp, EXIT_BAD_INPUT,
                      "inclination must be between 0 and %s, got '%s'%s",
                      f[C_INC] == 1.0 ? "3.14159 rad" : "180 deg", csv_cell(c, r, col[C_INC]),
                      ok[C_MD] ? at : "");
            bad = 1;
            if (errs_add(&e, &tmp))
                goto fail;
        }
        if (ok[C_AZI] && !(v[C_AZI] >= 0 && v[C_AZI] <= 2 * PI)) {
            csv_error(c, r, col[C_AZI], &tmp, EXIT_BAD_INPUT,
                      "azimuth must be between 0 and %s, got '%s'%s",
                      f[C_AZI] == 1.0 ? "6.28319 rad" : "360 deg", csv_cell(c, r, col[C_AZI]),
                      ok[C_MD] ? at : "");
            bad = 1;
            if (errs_add(&e, &tmp))
                goto fail;
        }
        if (bad || e.count > 0)
            continue;
        s->md[s->n] = v[C_MD];
        s->inc[s->n] = v[C_INC];
        s->azi[s->n] = v[C_AZI];
        s->line[s->n] = c->rows[r].line;
        if (s->tvd_file)
            s->tvd_file[s->n] = v[C_TVD];
        if (s->north_file)
            s->north_file[s->n] = v[C_NORTH];
        if (s->east_file)
            s->east_file[s->n] = v[C_EAST];
        s->n++;
    }
    if (e.count > 0)
        goto fail;
    if (s->n < 2) {
        if (c->nrows > 0)
            csv_error(c, c->nrows - 1, -1, d, EXIT_BAD_INPUT,
                      "a survey needs at least two stations, got %zu", s->n);
        else
            csv_error(c, (size_t)-1, -1, d, EXIT_BAD_INPUT,
                      "a survey needs at least two stations, got none");
        survey_free(s);
        return NULL;
    }
    /* Tie-in: the TVD (and N/E, when present) of the first row. */
    if (s->tvd_file != NULL && isfinite(s->tvd_file[0])) {
        s->has_tie = 1;
        s->tie_tvd = s->tvd_file[0];
        s->tie_has_north = s->north_file != NULL && isfinite(s->north_file[0]);
        s->tie_has_east = s->east_file != NULL && isfinite(s->east_file[0]);
        s->tie_north = s->tie_has_north ? s->north_file[0] : 0.0;
        s->tie_east = s->tie_has_east ? s->east_file[0] : 0.0;
    }
    return s;

fail:
    survey_free(s);
    return NULL;
}

struct survey *survey_parse(const char *buf, size_t len, const char *name,
                            const struct survey_opts *opt, struct diag *d)
{
    struct csv *c = csv_parse(buf, len, name, d);
    struct survey *s;

    if (c == NULL)
        return NULL;
    s = survey_from_csv(c, opt, d);
    csv_free(c);
    return s;
}

struct survey *survey_read(const char *path, const struct survey_opts *opt, struct diag *d)
{
    struct csv *c = csv_read(path, d);
    struct survey *s;

    if (c == NULL)
        return NULL;
    s = survey_from_csv(c, opt, d);
    csv_free(c);
    return s;
}

struct survey *survey_from_arrays(size_t n, const double *md, const double *inc, const double *azi,
                                  struct diag *d)
{
    struct survey *s;
    size_t i;

    if (n < 2)
        return diag_set(d, EXIT_BAD_INPUT, NULL, 0, 0,
                        "a survey needs at least two stations, got %zu", n),
               NULL;
    for (i = 0; i < n; i++) {
        if (!isfinite(md[i]) || md[i] < 0 || (i > 0 && !(md[i] > md[i - 1])))
            return diag_set(d, EXIT_BAD_INPUT, NULL, 0, 0,
                            "station %zu: measured depth must increase, got %g m", i + 1, md[i]),
                   NULL;
        if (!(inc[i] >= 0 && inc[i] <= PI))
            return diag_set(d, EXIT_BAD_INPUT, NULL, 0, 0,
                            "station %zu: inclination must be between 0 and 180 deg, got %g deg",
                            i + 1, inc[i] * 180 / PI),
                   NULL;
        if (!(azi[i] >= 0 && azi[i] <= 2 * PI))
            return diag_set(d, EXIT_BAD_INPUT, NULL, 0, 0,
                            "station %zu: azimuth must be between 0 and 360 deg, got %g deg", i + 1,
                            azi[i] * 180 / PI),
                   NULL;
    }
    s = survey_new(n, 0, 0, 0);
    if (s == NULL)
        return diag_set(d, EXIT_SYSTEM, NULL, 0, 0, "out of memory"), NULL;
    memcpy(s->md, md, n * sizeof *md);
    memcpy(s->inc, inc, n * sizeof *inc);
    memcpy(s->azi, azi, n * sizeof *azi);
    s->n = n;
    return s;
}
