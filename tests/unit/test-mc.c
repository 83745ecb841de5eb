/*
 * Unit tests of the Monte Carlo statistics (src/mc.c: summaries, histogram
 * bins) and of the design key report.monte_carlo (src/mcstudy.c), against
 * hand values: the mean, SD and linear quantiles of 1..10, the bins of
 * evenly spread values.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design.h"
#include "mc.h"
#include "mcstudy.h"
#include "testlib.h"

#ifndef SRCDIR
#define SRCDIR "."
#endif

/* The smallest design, in a buffer named so that it finds designs/c47-buildup-survey.csv. */
static const char bufname[] = SRCDIR "/designs/test.yaml", minimal[] =
    "survey: { file: c47-buildup-survey.csv }\nsection: { from: 740.5 m, to: 1408.5 m }\n"
    "field:\n  string: 2-3/8 DP 4.85\n";

/* 1..10 in any order, with a NaN: mean 5.5, SD sqrt(55/6), quantiles at index 9 p. */
static void test_summary(void)
{
    double x[] = {7, 3, NAN, 10, 1, 5, 9, 2, 8, 6, 4};
    struct mc_summary s;

    mc_summarize(x, sizeof x / sizeof x[0], &s);
    test_ok(s.n == 10, "summary: the NaN is skipped");
    test_rel(s.mean, 5.5, 1e-15, "summary: mean of 1..10");
    test_rel(s.sd, sqrt(55.0 / 6.0), 1e-14, "summary: SD (n - 1) of 1..10");
    test_rel(s.q05, 1.45, 1e-14, "summary: q05 = 1 + 0.45 (index 9 x 0.05)");
    test_rel(s.q50, 5.5, 1e-14, "summary: q50");
    test_rel(s.q95, 9.55, 1e-14, "summary: q95 = 9 + 0.55");
    test_ok(s.min == 1 && s.max == 10, "summary: min and max");
    mc_summarize(x, 0, &s);
    test_ok(s.n == 0 && isnan(s.mean) && isnan(s.q50), "summary: nothing gives NaN");
}

/* Bins of 0.3..9.7 for 100 values: about 10, width 1 from 0; the counts. */
static void test_hist(void)
{
    double x[] = {0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5, 9.7, NAN, 10.0, -0.1};
    struct mc_hist h;
    size_t k, ok = 1;

    mc_hist_bins(&h, 0.3, 9.7, 100);
    test_ok(h.nbins == 10, "hist: about sqrt(100) bins");
    test_abs(h.lo, 0, 1e-15, "hist: lo a multiple of the width");
    test_abs(h.width, 1, 1e-15, "hist: a nice width");
    mc_hist_fill(&h, x, sizeof x / sizeof x[0]);
    for (k = 0; k < 9; k++)
        ok = ok && h.count[k] == 1;
    test_ok(ok && h.count[9] == 2, "hist: one value a bin, 9.5 and 9.7 in the last");
    test_ok(h.n == 11, "hist: NaN and values outside the bins are left out");
    mc_hist_bins(&h, 2270, 2270, 50);
    test_ok(h.nbins == 1 && h.lo < 2270 && h.lo + h.width > 2270, "hist: one value, one bin");
    mc_hist_bins(&h, 0, 1000, 10000);
    test_ok(h.nbins == 21 && h.width == 50, "hist: at most 25 bins aimed at (1000 / 25 -> 50)");
    mc_hist_bins(&h, 0, 1, 3);
    test_ok(h.nbins >= 5 && h.nbins <= MC_HIST_MAX_BINS, "hist: at least 5 bins aimed at");
}

/* Parse a design with a report block; NULL with d set. */
static struct design *parse(const char *report, struct diag *d)
{
    char text[2048];

    snprintf(text, sizeof text, "%s%s", minimal, report);
    diag_clear(d);
    return design_parse(bufname, text, strlen(text), d);
}

/* One refused report block: the message contains want, at line. */
static void refused(const char *report, const char *want, int line, const char *what)
{
    struct diag d;
    struct design *des = parse(report, &d);

    test_ok(des == NULL && strstr(d.msg, want) != NULL && d.line == line, what);
    if (des != NULL || strstr(d.msg, want) == NULL || d.line != line)
        printf("#   got line %d: %s\n", d.line, d.msg);
    design_free(des);
}

static void test_key(void)
{
    struct design *des;
    struct diag d;

    /* in a flow mapping the comma ends the value: quote it there */
    des = parse("report:\n  monte_carlo:\n    sample:\n      field: {friction: 'normal(0.25, 0.03)'}\n"
                "      lab.bent_pipe_length: uniform(9, 11) m\n",
                &d);
    test_ok(des != NULL && des->mc != NULL, "key: report.monte_carlo loads");
    if (des != NULL && des->mc != NULL) {
        const struct mcstudy_config *c = des->mc;
        test_ok(c->samples == MCSTUDY_DEFAULT_SAMPLES && c->seed == MCSTUDY_DEFAULT_SEED,
                "key: samples and seed default");
        test_ok(c->nkeys == 2 && strcmp(c->key[0], "field.friction") == 0 &&
                    strcmp(c->key[1], "lab.bent_pipe_length") == 0,
                "key: nested and dotted keys");
        test_ok(c->dist[0].kind == MC_NORMAL && c->dist[0].a == 0.25 && c->dist[0].b == 0.03,
                "key: normal(0.25, 0.03)");
        test_ok(c->dist[1].kind == MC_UNIFORM && strcmp(c->dist[1].unit, "m") == 0,
                "key: uniform with a unit");
        test_ok(strstr(c->where[0], "designs/test.yaml:8:") != NULL, "key: where each one is");
        test_ok(strstr(c->doc, "monte_carlo") != NULL,
                "key: the document kept for the samples");
    }
    design_free(des);
    des = parse("report: {monte_carlo: {samples: 50, seed: 9, sample: {field.friction: "
                "'normal(0.3, 0.01)'}}}\n",
                &d);
    test_ok(des != NULL && des->mc->samples == 50 && des->mc->seed == 9, "key: samples, seed");
    design_free(des);
    refused("report:\n  monte_carlo:\n    samples: 1\n    sample: {field.friction: "
            "'normal(0.25, 0.03)'}\n",
            "report.monte_carlo.samples", 7, "key: at least 2 samples");
    refused("report:\n  monte_carlo:\n    sample:\n      field.friction: normal(0.25)\n",
            "normal(MEAN,SD) needs two numbers", 8, "key: a bad distribution, at its line");
    refused("report:\n  monte_carlo:\n    sample:\n      field.friction: normal(0.25, 0.03)\n"
            "      field: {friction: normal(0.2, 0.01)}\n",
            "field.friction is sampled twice", 9, "key: a key sampled twice");
    refused("report:\n  monte_carlo:\n    sample: {}\n", "names no key", 7, "key: no key");
    refused("report:\n  monte_carlo:\n    sampels: 3\n", "did you mean 'samples'", 7,
            "key: unknown keys name the nearest");
    refused("report:\n  monte_carlo: {samples: 3}\n", "sample", 6, "key: sample is required");
}

int main(void)
{
    test_summary();
    test_hist();
    test_key();
    return test_done();
}
