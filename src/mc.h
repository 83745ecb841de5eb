/*
 * Monte Carlo for studies (issue 16): the distributions a `--sample`
 * draws from, and the summary of an output over the draws.
 */
#ifndef BENDRIG_MC_H
#define BENDRIG_MC_H

#include <stddef.h>

#include <gsl/gsl_rng.h>

#include "diag.h"

/* The distributions. */
enum mc_kind { MC_NORMAL, MC_UNIFORM };

/* One distribution: normal(a = mean, b = SD) or uniform(a, b), values in unit. */
struct mc_dist {
    enum mc_kind kind;
    double a, b;
    char unit[32]; /* appended to each drawn value ("" = the key's default unit) */
};

/*
 * Parse `KEY=normal(MEAN,SD)[ UNIT]` or `KEY=uniform(A,B)[ UNIT]` (SD >= 0,
 * A <= B, finite) into key (size bytes) and *m.  Returns 0, or -1 with d set
 * (EXIT_USAGE, "--sample ARG: error: ...").
 */
int mc_parse(const char *arg, char *key, size_t size, struct mc_dist *m, struct diag *d);

/* One draw from m with r (GSL: gsl_ran_gaussian, gsl_ran_flat). */
double mc_draw(const struct mc_dist *m, gsl_rng *r);

/* The distribution's mean and standard deviation (closed form). */
double mc_mean(const struct mc_dist *m);
double mc_sd(const struct mc_dist *m);

/* Summary of one output over the cases. */
struct mc_summary {
    size_t n;         /* finite values summarized */
    double mean, sd;  /* sample mean and standard deviation (n - 1) */
    double min, max;  /* NAN when n = 0 */
    double q05, q50, q95; /* quantiles, linear between order statistics
                             (gsl_stats_quantile_from_sorted_data) */
};

/*
 * Summarize the finite values of x[0..n) (NaN skipped) into *s; x is
 * reordered (sorted).  Never fails.
 */
void mc_summarize(double *x, size_t n, struct mc_summary *s);

#endif
