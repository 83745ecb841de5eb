/* Rig logs: time, block position or velocity, top and bottom load (see riglog.h). */
#include "riglog.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csvread.h"
#include "units.h"

/* Accepted column names (lowercase, after csv_header_split). */
static const char *const time_names[] = {"time", "t", NULL};
static const char *const pos_names[] = {"bpos",           "position",  "block position",
                                        "block_position", "block pos", NULL};
static const char *const vel_names[] = {
    "velocity", "block velocity", "block_velocity", "bvel", "vel", NULL};
static const char *const top_names[] = {"hkl", "top", "top load", "top_load", "hookload", NULL};
static const char *const bottom_names[] = {"bottom", "bottom load", "bottom_load", NULL};

/* One column of the log: where it is and how to convert it to SI. */
struct col {
    int index;     /* -1 = absent */
    double factor; /* SI units per file unit */
};

/* Find a column by names; a second match or an unknown unit is an error.  0 or -1. */
static int find_col(const struct csv *csv, const char *const *names, enum unit_kind kind,
                    const char *what, struct col *c, struct diag *d)
{
    char unit[64];
    int dup;

    c->index = csv_find(csv, names, unit, sizeof unit, &dup);
    c->factor = 1.0;
    if (c->index < 0)
        return 0;
    if (dup >= 0)
        return csv_error(csv, (size_t)-1, dup, d, EXIT_BAD_INPUT,
                         "a second %s column '%s' (the first is column %d)", what,
                         csv->header.cell[dup], c->index + 1);
    if (unit[0] != '\0' && units_factor(kind, unit, &c->factor) != 0)
        return csv_error(csv, (size_t)-1, c->index, d, EXIT_BAD_INPUT,
                         "unknown unit '%s' for %s (accepted: %s)", unit, what,
                         units_accepted(kind));
    return 0;
}

/* Read cell (row, c) as a number in SI; blank gives NAN when blank_ok.  0 or -1. */
static int cell_value(const struct csv *csv, size_t row, const struct col *c, const char *what,
                      int blank_ok, double *v, struct diag *d)
{
    int rc = csv_number(csv, row, c->index, v);

    if (rc == 1) {
        if (blank_ok) {
            *v = NAN;
            return 0;
        }
        return csv_error(csv, row, c->index, d, EXIT_BAD_INPUT, "%s is missing", what);
    }
    if (rc < 0)
        return csv_error(csv, row, c->index, d, EXIT_BAD_INPUT, "%s must be a number, got '%s'",
                         what, csv_cell(csv, row, c->index));
    *v *= c->factor;
    return 0;
}

/* Allocate the sample arrays of log for n samples.  0 or -1. */
static int alloc_arrays(struct riglog *log, size_t n, int top, int bottom)
{
    log->t = malloc(n * sizeof *log->t);
    log->pos = malloc(n * sizeof *log->pos);
    log->line = malloc(n * sizeof *log->line);
    if (top)
        log->top = malloc(n * sizeof *log->top);
    if (bottom)
        log->bottom = malloc(n * sizeof *log->bottom);
    return log->t == NULL || log->pos == NULL || log->line == NULL || (top && log->top == NULL) ||
                   (bottom && log->bottom == NULL)
               ? -1
               : 0;
}

/* qsort comparison of doubles. */
static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/*
 * Median time step and gap warnings (steps above RIGLOG_GAP_FACTOR medians);
 * a step above RIGLOG_MAX_GAP_FACTOR medians is an error.  0, or -1 with d set.
 */
static int find_gaps(struct riglog *log, const struct csv *csv, int time_col, struct diag *d)
{
    size_t i, m = log->n > 1 ? log->n - 1 : 1;
    double *dt = log->n > 1 ? malloc(m * sizeof *dt) : NULL;

    if (log->n < 2)
        return 0;
    if (dt == NULL)
        return diag_set(d, EXIT_SYSTEM, NULL, 0, 0, "out of memory");
    for (i = 0; i < m; i++)
        dt[i] = log->t[i + 1] - log->t[i];
    qsort(dt, m, sizeof *dt, cmp_double);
    log->dt_median = m % 2 ? dt[m / 2] : 0.5 * (dt[m / 2 - 1] + dt[m / 2]);
    free(dt);
    for (i = 1; i < log->n; i++) {
        double step = log->t[i] - log->t[i - 1];
        if (step > RIGLOG_MAX_GAP_FACTOR * log->dt_median)
            return csv_error(csv, i, time_col, d, EXIT_BAD_INPUT,
                             "gap of %g s after %g s (line %d) is more than %g median steps: "
                             "the log holds separate runs; give each run its own log file",
                             step, log->t0 + log->t[i - 1], log->line[i - 1],
                             RIGLOG_MAX_GAP_FACTOR);
        if (step > RIGLOG_GAP_FACTOR * log->dt_median) {
            struct riglog_warning *w;
            if (log->nwarn == RIGLOG_MAX_WARNINGS) {
                log->nwarn_dropped++;
                continue;
            }
            w = &log->warn[log->nwarn++];
            w->line = log->line[i];
            w->col = 1;
            snprintf(w->msg, sizeof w->msg,
                     "gap of %g s in the time column after %g s (line %d), %.3g times the "
                     "median step",
                     step, log->t0 + log->t[i - 1], log->line[i - 1], step / log->dt_median);
        }
    }
    return 0;
}

/* Build a log from a split table.  NULL with d set. */
static struct riglog *from_csv(const struct csv *csv, struct diag *d)
{
    struct col tc, pc, vc, topc, botc;
    struct riglog *log;
    size_t i;
    int time_col;
    double v_prev = 0.0;

    if (find_col(csv, time_names, UNIT_TIME, "time", &tc, d) < 0 ||
        find_col(csv, pos_names, UNIT_LENGTH, "block position", &pc, d) < 0 ||
        find_col(csv, vel_names, UNIT_VELOCITY, "block velocity", &vc, d) < 0 ||
        find_col(csv, top_names, UNIT_FORCE, "top load", &topc, d) < 0 ||
        find_col(csv, bottom_names, UNIT_FORCE, "bottom load", &botc, d) < 0)
        return NULL;
    if (tc.index < 0) {
        csv_error(csv, (size_t)-1, -1, d, EXIT_BAD_INPUT, "a rig log needs a 'time' column");
        return NULL;
    }
    if (pc.index < 0 && vc.index < 0) {
        csv_error(csv, (size_t)-1, -1, d, EXIT_BAD_INPUT,
                  "a rig log needs a block position ('bpos') or velocity ('velocity') column");
        return NULL;
    }
    if (topc.index < 0 && botc.index < 0) {
        csv_error(csv, (size_t)-1, -1, d, EXIT_BAD_INPUT,
                  "a rig log needs a top load ('hkl') or bottom load ('bottom') column");
        return NULL;
    }
    if (csv->nrows < RIGLOG_MIN_SAMPLES) {
        csv_error(csv, (size_t)-1, -1, d, EXIT_BAD_INPUT,
                  "a rig log needs at least %d samples, got %zu", RIGLOG_MIN_SAMPLES, csv->nrows);
        return NULL;
    }
    log = calloc(1, sizeof *log);
    if (log == NULL || alloc_arrays(log, csv->nrows, topc.index >= 0, botc.index >= 0) < 0) {
        riglog_free(log);
        diag_set(d, EXIT_SYSTEM, NULL, 0, 0, "out of memory");
        return NULL;
    }
    snprintf(log->file, sizeof log->file, "%s", csv->name);
    log->n = csv->nrows;
    log->pos_from_velocity = pc.index < 0;
    time_col = tc.index;
    for (i = 0; i < csv->nrows; i++) {
        double v;
        log->line[i] = csv->rows[i].line;
        if (cell_value(csv, i, &tc, "time", 0, &log->t[i], d) < 0)
            goto fail;
        if (i > 0 && log->t[i] == log->t[i - 1]) {
            csv_error(csv, i, time_col, d, EXIT_BAD_INPUT, "duplicate time '%s' (also on line %d)",
                      csv_cell(csv, i, time_col), log->line[i - 1]);
            goto fail;
        }
        if (i > 0 && log->t[i] < log->t[i - 1]) {
            csv_error(csv, i, time_col, d, EXIT_BAD_INPUT,
                      "time goes back to '%s' from %g s on line %d (times must increase)",
                      csv_cell(csv, i, time_col), log->t[i - 1], log->line[i - 1]);
            goto fail;
        }
        if (pc.index >= 0) {
            if (cell_value(csv, i, &pc, "block position", 0, &log->pos[i], d) < 0)
                goto fail;
        } else {
            if (cell_value(csv, i, &vc, "block velocity", 0, &v, d) < 0)
                goto fail;
            /* trapezoidal rule: x_i = x_{i-1} + (v_i + v_{i-1}) (t_i - t_{i-1}) / 2 */
            log->pos[i] =
                i == 0 ? 0.0 : log->pos[i - 1] + 0.5 * (v + v_prev) * (log->t[i] - log->t[i - 1]);
            v_prev = v;
        }
        if (topc.index >= 0) {
            if (cell_value(csv, i, &topc, "top load", 1, &log->top[i], d) < 0)
                goto fail;
            log->ntop += !isnan(log->top[i]);
        }
        if (botc.index >= 0) {
            if (cell_value(csv, i, &botc, "bottom load", 1, &log->bottom[i], d) < 0)
                goto fail;
            log->nbottom += !isnan(log->bottom[i]);
        }
    }
    if (log->ntop + log->nbottom == 0) {
        csv_error(csv, (size_t)-1, topc.index >= 0 ? topc.index : botc.index, d, EXIT_BAD_INPUT,
                  "every load cell of the log is blank");
        goto fail;
    }
    /* Times from the first sample: an epoch-stamped log simulates as one from 0. */
    log->t0 = log->t[0];
    for (i = 0; i < log->n; i++)
        log->t[i] -= log->t0;
    if (find_gaps(log, csv, time_col, d) < 0)
        goto fail;
    return log;
fail:
    riglog_free(log);
    return NULL;
}

/* The log in csv (NULL: the CSV reader failed, d set), freeing csv. */
static struct riglog *from_csv_free(struct csv *csv, struct diag *d)
{
    struct riglog *log;

    if (csv == NULL)
        return NULL;
    log = from_csv(csv, d);
    csv_free(csv);
    return log;
}

struct riglog *riglog_read(const char *path, struct diag *d)
{
    return from_csv_free(csv_read(path, d), d);
}

struct riglog *riglog_parse(const char *buf, size_t len, const char *name, struct diag *d)
{
    return from_csv_free(csv_parse(buf, len, name, d), d);
}

void riglog_free(struct riglog *log)
{
    if (log == NULL)
        return;
    free(log->t);
    free(log->pos);
    free(log->top);
    free(log->bottom);
    free(log->line);
    free(log);
}

double riglog_pos_at(const struct riglog *log, double t)
{
    size_t lo = 0, hi = log->n - 1;

    if (t <= log->t[0])
        return log->pos[0];
    if (t >= log->t[hi])
        return log->pos[hi];
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (log->t[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return log->pos[lo] +
           (log->pos[hi] - log->pos[lo]) * (t - log->t[lo]) / (log->t[hi] - log->t[lo]);
}
