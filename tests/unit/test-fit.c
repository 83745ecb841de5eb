/*
 * Unit tests of the calibration (fit.c) and the `measurements:` parser
 * (meascfg.c): synthetic logs from the chain with known parameters are
 * fitted back (issue 8 acceptance), eq. (8), comparison, error paths.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chain.h"
#include "fit.h"
#include "meascfg.h"
#include "riglog.h"
#include "testlib.h"
#include "yamldoc.h"

/* The issue 8 truth: mu = 0.27, damping 800 N*s/m. */
#define TRUE_MU 0.27
#define TRUE_DAMPING 800.0

/*
 * The thesis's four-block chain (Tables 6-8, doc/validation.md "Dynamic test case")
 * with the issue 8 truth, pulled as in designs/fit-example.yaml: still to
 * 1 s, 0.2 m/s^2 to 1.5 s (0.1 m/s), to 8 s, sampled every dt.
 */
static struct chain *thesis_chain(double dt, double end)
{
    static const double m[4] = {2000, 20.38, 20.38, 20.38};
    static const double th[4] = {1.57, 1.32, 0.84, 0.31};
    static const double dth[4] = {0, 0.25, 0.22, 0.31};
    static const double K[4] = {277310, 4151, 4151, 277310};
    struct chain *c = chain_alloc(4);
    int k;

    for (k = 0; k < 4; k++) {
        c->block[k].mass = m[k];
        c->block[k].incl = th[k];
        c->block[k].dincl = dth[k];
        c->block[k].spring = K[k];
        c->block[k].damping = TRUE_DAMPING;
    }
    c->friction.mu = TRUE_MU;
    c->buoyancy = 0.79;
    c->gravity = 9.81;
    c->bpos.kind = CHAIN_BPOS_PROFILE;
    c->bpos.profile.still_until = 1.0;
    c->bpos.profile.accelerate_until = 1.5;
    c->bpos.profile.acceleration = 0.2;
    c->bpos.profile.end = end;
    c->output_interval = dt;
    return c;
}

/* Copy n doubles (NULL when src is NULL). */
static double *dup_array(const double *src, size_t n)
{
    double *p;

    if (src == NULL)
        return NULL;
    p = malloc(n * sizeof *p);
    memcpy(p, src, n * sizeof *p);
    return p;
}

/* A log (freed by riglog_free) synthesized from c with relative noise and seed. */
static struct riglog *synth_log(const struct chain *c, double noise, unsigned long seed,
                                int with_bottom)
{
    struct chain_result *r = chain_result_alloc(c);
    struct riglog *log = calloc(1, sizeof *log);
    struct diag d;
    size_t i;

    diag_clear(&d);
    if (fit_synthesize(c, noise, seed, r, &d) < 0) {
        diag_print(&d, stdout);
        chain_result_free(r);
        free(log);
        return NULL;
    }
    snprintf(log->file, sizeof log->file, "synthetic");
    log->n = r->n_out;
    log->t = dup_array(r->time, r->n_out);
    log->pos = dup_array(r->bpos, r->n_out);
    log->top = dup_array(r->hkl, r->n_out);
    log->bottom = with_bottom ? dup_array(r->bottom, r->n_out) : NULL;
    log->line = calloc(r->n_out, sizeof *log->line);
    for (i = 0; i < log->n; i++)
        log->line[i] = (int)i + 2;
    log->ntop = log->n;
    log->nbottom = with_bottom ? log->n : 0;
    chain_result_free(r);
    return log;
}

/* Options starting away from the truth, as designs/fit-example.yaml does. */
static void start_options(struct fit_options *o)
{
    fit_options_default(o);
    o->bound[FIT_FRICTION].initial = 0.2;
    o->bound[FIT_DAMPING].initial = 300;
}

/* Run a fit of one log; NULL on failure (message printed). */
static struct fit_result *fit_one(const struct chain *c, const struct riglog *log,
                                  const struct fit_options *o)
{
    struct fit_result *res = NULL;
    struct diag d;

    diag_clear(&d);
    if (fit_run(c, &log, 1, o, &res, &d) < 0) {
        printf("# fit failed: %s\n", d.msg);
        return NULL;
    }
    return res;
}

/* Issue 8 acceptance: noise-free and 1 % noise logs are fitted back. */
static void test_acceptance(void)
{
    struct chain *c = thesis_chain(0.005, 8.0);
    struct riglog *clean = synth_log(c, 0.0, 0, 0), *noisy = synth_log(c, 0.01, 8, 0);
    struct fit_options o;
    struct fit_result *r;

    start_options(&o);
    /* the model is driven by the sampled position (Steffen interpolation) while the
       log was made with the profile: the mismatch must stay below 1e-4 */
    r = fit_one(c, clean, &o);
    if (test_ok(r != NULL, "noise-free fit runs")) {
        test_ok(r->converged, "noise-free fit converged");
        /* issue 8: a fit on noise-free data recovers mu and damping to 1e-4 */
        test_rel(r->param[0].value, TRUE_MU, 1e-4, "noise-free: mu = 0.27 to 1e-4");
        test_rel(r->param[1].value, TRUE_DAMPING, 1e-4, "noise-free: damping = 800 to 1e-4");
        test_ok(r->rms < 0.01 && r->rms_initial > 1000,
                "noise-free: residual RMS below 0.01 N from over 1000 N at the start");
        test_ok(strcmp(r->param[0].name, "friction") == 0 &&
                    strcmp(r->param[1].name, "damping") == 0,
                "parameters named friction, damping");
    }
    fit_result_free(r);

    r = fit_one(c, noisy, &o);
    if (test_ok(r != NULL, "1 % noise fit runs")) {
        double s = 0;
        size_t i;
        /* issue 8: 1 % seeded Gaussian noise on the load, fitted back within 2 % */
        test_rel(r->param[0].value, TRUE_MU, 0.02, "1 % noise: mu within 2 %");
        test_rel(r->param[1].value, TRUE_DAMPING, 0.02, "1 % noise: damping within 2 %");
        /* the estimates lie within 3 standard errors of the truth */
        test_ok(fabs(r->param[0].value - TRUE_MU) < 3 * r->param[0].se &&
                    fabs(r->param[1].value - TRUE_DAMPING) < 3 * r->param[1].se,
                "1 % noise: truth within 3 standard errors");
        /* the residual RMS is the noise: 1 % of loads of 5400-5800 N */
        for (i = 0; i < noisy->n; i++)
            s += (0.01 * clean->top[i]) * (0.01 * clean->top[i]);
        test_rel(r->rms, sqrt(s / (double)noisy->n), 0.05,
                 "1 % noise: residual RMS equals the noise level (5 %)");
        /* correlation: symmetric, unit diagonal, mu and damping trade against each
           other (both raise the load while moving) */
        test_abs(r->corr[0], 1.0, 1e-12, "correlation diagonal is 1");
        test_abs(r->corr[1], r->corr[2], 1e-12, "correlation is symmetric");
        test_ok(r->corr[1] < 0 && r->corr[1] > -1, "mu and damping negatively correlated");
        test_ok(r->dof == noisy->n - 2, "degrees of freedom = samples - parameters");
        /* the fitted values set into a chain reproduce the fit's residual RMS */
        {
            struct chain *k = chain_copy(c);
            struct fit_compare cmp[2];
            struct diag d;
            double sheave;
            diag_clear(&d);
            fit_apply(r, k, &sheave);
            test_ok(k->friction.mu == r->param[0].value &&
                        k->block[2].damping == r->param[1].value && sheave == 0,
                    "fit_apply sets friction and damping");
            test_ok(fit_compare_run(k, noisy, cmp, NULL, &d) == 0, "compare with the fitted chain");
            test_rel(cmp[0].rms, r->rms_top, 1e-9, "compare rms = fit rms at the estimates");
            chain_free(k);
        }
    }
    fit_result_free(r);
    riglog_free(clean);
    riglog_free(noisy);
    chain_free(c);
}

/* Non-uniform log times (the reader allows them) fit as well as uniform ones. */
static void test_nonuniform(void)
{
    struct chain *c = thesis_chain(0.005, 4.0);
    size_t n = 700, i;
    double *t = malloc(n * sizeof *t);
    struct riglog *log;
    struct fit_options o;
    struct fit_result *r;

    /* t_i = 4 (i / (n-1))^1.5: steps from 0.2 ms to 8.6 ms */
    for (i = 0; i < n; i++)
        t[i] = 4.0 * pow((double)i / (double)(n - 1), 1.5);
    c->out_times = t;
    c->n_out_times = n;
    log = synth_log(c, 0.0, 0, 0);
    c->out_times = NULL;
    c->n_out_times = 0;
    start_options(&o);
    r = fit_one(c, log, &o);
    if (test_ok(r != NULL, "non-uniform log fit runs")) {
        test_rel(r->param[0].value, TRUE_MU, 1e-4, "non-uniform times: mu to 1e-4");
        test_rel(r->param[1].value, TRUE_DAMPING, 1e-4, "non-uniform times: damping to 1e-4");
    }
    fit_result_free(r);
    riglog_free(log);
    free(t);
    chain_free(c);
}

/* Two logs fitted together, one starting at 100 s: the model only sees relative times. */
static void test_two_logs(void)
{
    struct chain *c = thesis_chain(0.01, 3.0);
    struct riglog *logs[2];
    struct fit_options o;
    struct fit_result *r = NULL;
    struct diag d;
    size_t i;

    logs[0] = synth_log(c, 0.0, 0, 0);
    /* a second pull: 0.1 m/s^2 from 0.5 s to 1.5 s (0.1 m/s), to 3 s */
    c->bpos.profile.still_until = 0.5;
    c->bpos.profile.accelerate_until = 1.5;
    c->bpos.profile.acceleration = 0.1;
    logs[1] = synth_log(c, 0.0, 0, 1);
    for (i = 0; i < logs[1]->n; i++)
        logs[1]->t[i] += 100.0;
    start_options(&o);
    diag_clear(&d);
    if (test_ok(fit_run(c, (const struct riglog *const *)logs, 2, &o, &r, &d) == 0,
                "two logs fit together")) {
        test_rel(r->param[0].value, TRUE_MU, 1e-4, "two logs: mu to 1e-4");
        test_rel(r->param[1].value, TRUE_DAMPING, 1e-4, "two logs: damping to 1e-4");
        /* 301 top loads in each, and the second log's 301 bottom loads */
        test_ok(r->ntop == 602 && r->nbottom == 301, "two logs: 602 top and 301 bottom loads");
    }
    fit_result_free(r);
    riglog_free(logs[0]);
    riglog_free(logs[1]);
    chain_free(c);
}

/* Optional parameters: sheave friction with both loads, stochastic amplitude, per block. */
static void test_optional(void)
{
    struct chain *c = thesis_chain(0.005, 4.0);
    struct riglog *log = synth_log(c, 0.0, 0, 1);
    struct fit_options o;
    struct fit_result *r;
    size_t i;
    /* the top load cell reads through a sheave: Euler-Eytelwein T_out = T_in exp(mu_s wrap) */
    const double mu_s = 0.05, factor = exp(mu_s * FIT_DEFAULT_SHEAVE_WRAP);

    for (i = 0; i < log->n; i++)
        log->top[i] *= factor;
    start_options(&o);
    o.bound[FIT_SHEAVE].enabled = 1;
    r = fit_one(c, log, &o);
    if (test_ok(r != NULL && r->np == 3, "sheave fit runs with 3 parameters")) {
        test_rel(r->param[2].value, mu_s, 1e-4, "sheave friction 0.05 recovered (top and bottom)");
        test_rel(r->param[0].value, TRUE_MU, 1e-4, "mu recovered beside the sheave");
        test_rel(r->param[1].value, TRUE_DAMPING, 1e-4, "damping recovered beside the sheave");
        test_ok(r->ntop == log->n && r->nbottom == log->n, "both loads used");
    }
    fit_result_free(r);
    riglog_free(log);

    /* per-block friction: the truth has different factors; both loads are fitted */
    c->block[0].mu = 0.27;
    c->block[1].mu = 0.22;
    c->block[2].mu = 0.30;
    c->block[3].mu = 0.25;
    log = synth_log(c, 0.0, 0, 1);
    start_options(&o);
    o.bound[FIT_BLOCK_FRICTION].enabled = 1;
    o.bound[FIT_BLOCK_FRICTION].initial = 0.2;
    r = fit_one(c, log, &o);
    if (test_ok(r != NULL && r->np == 5, "per-block fit runs with 5 parameters")) {
        test_rel(r->param[0].value, 0.27, 1e-3, "block 1 friction 0.27");
        test_rel(r->param[1].value, 0.22, 1e-3, "block 2 friction 0.22");
        test_rel(r->param[2].value, 0.30, 1e-3, "block 3 friction 0.30");
        test_rel(r->param[3].value, 0.25, 1e-3, "block 4 friction 0.25");
        test_rel(r->param[4].value, TRUE_DAMPING, 1e-3, "damping beside per-block friction");
        test_str(r->param[1].name, "friction_2", "per-block parameter names");
    }
    fit_result_free(r);
    riglog_free(log);
    for (i = 0; i < 4; i++)
        c->block[i].mu = NAN;

    /* eq. (9) amplitude with the log's seed (a synthetic log repeats it exactly) */
    c->friction.stoch_amplitude = 0.02;
    c->friction.seed = 5;
    log = synth_log(c, 0.0, 0, 0);
    start_options(&o);
    o.bound[FIT_STOCHASTIC].enabled = 1;
    o.bound[FIT_STOCHASTIC].initial = 0.005;
    r = fit_one(c, log, &o);
    if (test_ok(r != NULL && r->np == 3, "stochastic fit runs with 3 parameters"))
        test_rel(r->param[2].value, 0.02, 1e-3, "stochastic amplitude 0.02 recovered");
    fit_result_free(r);
    riglog_free(log);
    chain_free(c);
}

/* The thesis's own pull (3 mm/s): the damping hardly shows, and the fit says so. */
static void test_unidentifiable(void)
{
    struct chain *c = thesis_chain(0.05, 30.0);
    struct riglog *log;
    struct fit_options o;
    struct fit_result *r;

    /* Table 8 profile: still to 10 s, 0.001 m/s^2 to 13 s, 3 mm/s to 30 s */
    c->bpos.profile.still_until = 10;
    c->bpos.profile.accelerate_until = 13;
    c->bpos.profile.acceleration = 0.001;
    log = synth_log(c, 0.01, 3, 0);
    start_options(&o);
    r = fit_one(c, log, &o);
    /* D v = 800 * 0.003 = 2.4 N per block against 54 N noise: se(D) is tens of % */
    if (test_ok(r != NULL, "slow-pull fit runs"))
        test_ok(r->param[1].se > 0.1 * r->param[1].value,
                "slow pull: damping standard error above 10 % (not identifiable)");
    fit_result_free(r);
    riglog_free(log);
    chain_free(c);
}

/* Eq. (8) and the static load. */
static void test_static(void)
{
    struct chain *c = thesis_chain(0.005, 8.0), *one = chain_alloc(1);
    double F[4], normal, W, hkl, v = 0.1;
    struct riglog *log;
    struct fit_static s;
    struct diag d;
    size_t i;

    /* at v = 0 the load is chain.c's static top force (eqs. 59/63) */
    chain_static_forces(c, CHAIN_INIT_STATIC, F);
    test_rel(fit_static_load(c, NAN, 0.0, NULL), F[3], 1e-12,
             "static load at rest = chain_static_forces top force");
    c->friction.mu = 0.25;
    for (i = 0; i < 4; i++)
        c->block[i].damping = 300;
    /* issue 5: the thesis case's static top force is 4962.10 N */
    test_abs(fit_static_load(c, 0.25, 0.0, NULL), 4962.10, 0.01,
             "thesis case static top force 4962.10 N (issue 5)");
    c->friction.mu = TRUE_MU;
    for (i = 0; i < 4; i++)
        c->block[i].damping = TRUE_DAMPING;

    /* closed form: one block on a straight incline, F = W (cos th + mu sin th) + D v */
    one->block[0].mass = 100;
    one->block[0].incl = 0.6;
    one->block[0].spring = 1e5;
    one->block[0].damping = 50;
    one->buoyancy = 0.8;
    W = 0.8 * 100 * 9.81;
    test_rel(fit_static_load(one, 0.3, 0.2, &normal), W * (cos(0.6) + 0.3 * sin(0.6)) + 50 * 0.2,
             1e-14, "straight incline: W (cos + mu sin) + D v");
    test_rel(normal, W * sin(0.6), 1e-14, "straight incline: |N| = W sin th");

    /* a log at exactly the steady load for mu 0.3: eq. (8) returns 0.3 */
    hkl = fit_static_load(c, 0.3, v, NULL);
    log = synth_log(c, 0.0, 0, 0);
    for (i = 0; i < log->n; i++) {
        log->pos[i] = v * log->t[i];
        log->top[i] = hkl;
    }
    diag_clear(&d);
    if (test_ok(fit_static(c, log, NAN, NAN, &s, &d) == 0, "eq. (8) on a steady log")) {
        test_rel(s.mu, 0.3, 1e-9, "eq. (8): mu_B of the exact steady load");
        test_rel(s.velocity, v, 1e-12, "eq. (8): block velocity from the positions");
        /* eq. (8) identity: mu_B |sum N| = HKL - W_V - F_D */
        test_rel(s.mu * s.normal, s.hkl - s.weight - s.drag, 1e-12,
                 "eq. (8): mu_B sum|N| = HKL - W_V - F_D");
        test_rel(s.from, 6.0, 1e-12, "automatic window: the last quarter (6-8 s)");
        test_ok(s.n == 401, "401 samples in 6-8 s at 5 ms");
    }
    /* load below the frictionless value */
    for (i = 0; i < log->n; i++)
        log->top[i] = 100.0;
    diag_clear(&d);
    test_ok(fit_static(c, log, NAN, NAN, &s, &d) < 0 && strstr(d.msg, "below the frictionless"),
            "eq. (8): load below the frictionless load is an error");
    /* the block does not move */
    for (i = 0; i < log->n; i++)
        log->pos[i] = 0.0;
    diag_clear(&d);
    test_ok(fit_static(c, log, NAN, NAN, &s, &d) < 0 && strstr(d.msg, "does not move up"),
            "eq. (8): no pull-out is an error");
    diag_clear(&d);
    test_ok(fit_static(c, log, 5, 4, &s, &d) < 0 && strstr(d.msg, "must end after"),
            "eq. (8): reversed window is an error");

    /* on the noise-free dynamic log the steady part gives nearly the dynamic mu */
    riglog_free(log);
    log = synth_log(c, 0.0, 0, 0);
    diag_clear(&d);
    if (test_ok(fit_static(c, log, 4, 8, &s, &d) == 0, "eq. (8) on the dynamic log"))
        test_rel(s.mu, TRUE_MU, 0.01, "eq. (8) within 1 % of the dynamic mu (4-8 s)");
    riglog_free(log);
    chain_free(one);
    chain_free(c);
}

/* Comparison of measured and simulated loads, and fit error paths. */
static void test_compare_errors(void)
{
    struct chain *c = thesis_chain(0.01, 3.0);
    struct riglog *log = synth_log(c, 0.0, 0, 1), *short_log;
    struct fit_compare cmp[2];
    struct fit_options o;
    struct fit_result *r = NULL;
    struct diag d;
    size_t i;

    /* measured = simulated + 10 N on the top: bias -10 N, rms 10 N */
    for (i = 0; i < log->n; i++)
        log->top[i] += 10.0;
    diag_clear(&d);
    if (test_ok(fit_compare_run(c, log, cmp, NULL, &d) == 0, "compare runs")) {
        test_abs(cmp[0].bias, -10.0, 1e-3, "compare: bias of a 10 N offset");
        test_abs(cmp[0].rms, 10.0, 1e-3, "compare: rms of a 10 N offset");
        test_abs(cmp[0].peak_err, -10.0, 1e-3, "compare: peak error of a 10 N offset");
        test_abs(cmp[1].rms, 0.0, 1e-3, "compare: bottom load matches");
        test_ok(cmp[0].n == log->n && cmp[1].n == log->n, "compare: every sample");
    }

    fit_options_default(&o);
    diag_clear(&d);
    test_ok(fit_run(c, NULL, 0, &o, &r, &d) < 0 && strstr(d.msg, "at least one rig log"),
            "fit without logs is an error");
    o.bound[FIT_FRICTION].min = 0.5;
    o.bound[FIT_FRICTION].max = 0.4;
    diag_clear(&d);
    test_ok(fit_run(c, (const struct riglog *const *)&log, 1, &o, &r, &d) < 0 &&
                strstr(d.msg, "min < max"),
            "min above max is an error");
    fit_options_default(&o);
    o.bound[FIT_FRICTION].initial = 1.5;
    diag_clear(&d);
    test_ok(fit_run(c, (const struct riglog *const *)&log, 1, &o, &r, &d) < 0 &&
                strstr(d.msg, "outside its bounds"),
            "initial outside the bounds is an error");
    fit_options_default(&o);
    o.bound[FIT_FRICTION].max = 50;
    diag_clear(&d);
    /* block 4: dth = 0.31 rad, 0.99 / tan(0.155) = 6.33 */
    test_ok(fit_run(c, (const struct riglog *const *)&log, 1, &o, &r, &d) < 0 &&
                strstr(d.msg, "lock the chain"),
            "a friction bound that locks the chain is an error");
    fit_options_default(&o);
    o.bound[FIT_DAMPING].initial = 200;
    o.bound[FIT_DAMPING].max = 100;
    diag_clear(&d);
    test_ok(fit_run(c, (const struct riglog *const *)&log, 1, &o, &r, &d) < 0 &&
                strstr(d.msg, "damping: initial value 200"),
            "damping initial above a given max is an error");
    fit_options_default(&o);
    o.use_top = o.use_bottom = 0;
    diag_clear(&d);
    test_ok(fit_run(c, (const struct riglog *const *)&log, 1, &o, &r, &d) < 0 &&
                strstr(d.msg, "cannot determine"),
            "no load selected is an error");
    short_log = synth_log(c, 0.0, 0, 0);
    short_log->n = 2;
    short_log->ntop = 2;
    fit_options_default(&o);
    diag_clear(&d);
    test_ok(fit_run(c, (const struct riglog *const *)&short_log, 1, &o, &r, &d) < 0,
            "two samples cannot determine two parameters");
    test_ok(r == NULL, "no result on failure");
    fit_result_free(NULL);
    riglog_free(short_log);
    riglog_free(log);
    chain_free(c);
}

/* Parse a measurements block; returns the config or NULL with d set. */
static struct meas_config *parse_meas(const char *text, struct diag *d)
{
    struct yamldoc y;
    struct meas_config *m = NULL;

    memset(&y, 0, sizeof y);
    diag_clear(d);
    if (yamldoc_load_buffer(&y, "dir/design.yaml", text, strlen(text), d) == 0)
        meascfg_parse(&y, yamldoc_map_get(&y, yamldoc_root(&y), "measurements"), &m, d);
    yamldoc_free(&y);
    return m;
}

/* The `measurements:` block. */
static void test_meascfg(void)
{
    struct diag d;
    struct meas_config *m = parse_meas("measurements:\n"
                                       "  logs: [a.csv, /abs/b.csv]\n"
                                       "  loads: bottom\n"
                                       "  fit:\n"
                                       "    friction: { initial: 0.2, min: 0.1, max: 0.6 }\n"
                                       "    damping: { initial: 0.3 kN*s/m }\n"
                                       "    sheave_friction: true\n"
                                       "    sheave_wrap: 90 deg\n"
                                       "    max_iterations: 20\n"
                                       "  steady: { from: 4 s, to: 8000 ms }\n",
                                       &d);

    if (test_ok(m != NULL, "measurements block parses")) {
        test_ok(m->nlogs == 2, "two logs");
        test_str(m->logs[0].path, "dir/a.csv", "log path relative to the design");
        test_str(m->logs[1].path, "/abs/b.csv", "absolute log path kept");
        test_ok(m->logs[0].line == 2, "log remembers its line");
        test_ok(!m->fit.use_top && m->fit.use_bottom, "loads: bottom");
        test_rel(m->fit.bound[FIT_FRICTION].max, 0.6, 1e-15, "friction max");
        test_rel(m->fit.bound[FIT_DAMPING].initial, 300, 1e-15, "damping 0.3 kN*s/m = 300 N*s/m");
        test_ok(m->fit.bound[FIT_SHEAVE].enabled && !m->fit.bound[FIT_STOCHASTIC].enabled,
                "sheave on, stochastic off");
        test_rel(m->fit.sheave_wrap, 3.14159265358979323846 / 2, 1e-15, "wrap 90 deg");
        test_ok(m->fit.max_iter == 20, "max_iterations");
        test_rel(m->steady_to, 8.0, 1e-15, "steady to 8000 ms = 8 s");
    }
    meascfg_free(m);
    meascfg_free(NULL);

    m = parse_meas("measurements:\n  log: a.csv\n", &d);
    test_ok(m == NULL && d.line == 2 && strstr(d.msg, "unknown key 'log'") &&
                strstr(d.msg, "did you mean 'logs'"),
            "unknown key suggests logs (line 2)");
    m = parse_meas("measurements:\n  loads: top\n", &d);
    test_ok(m == NULL && strstr(d.msg, "logs") != NULL, "logs is required");
    m = parse_meas("measurements:\n  logs: a.csv\n  fit:\n    friction: { min: 0.5, max: 0.2 }\n",
                   &d);
    test_ok(m == NULL && d.line == 4 && strstr(d.msg, "max must be above min"),
            "friction max below min, located");
    m = parse_meas("measurements:\n  logs: a.csv\n  fit:\n    sheave_friction: maybe\n", &d);
    test_ok(m == NULL && d.line == 4, "sheave_friction must be a boolean or mapping");
    m = parse_meas("measurements:\n  logs: a.csv\n  fit:\n    damping: { initial: 3 m }\n", &d);
    test_ok(m == NULL && d.line == 4 && strstr(d.msg, "expected a damping"), "damping in metres");
    m = parse_meas("measurements:\n  logs: a.csv\n  steady: { from: 8 s, to: 4 s }\n", &d);
    test_ok(m == NULL && d.line == 3 && strstr(d.msg, "to must be after from"),
            "reversed steady window");
    m = parse_meas("measurements:\n  logs: []\n", &d);
    test_ok(m == NULL && strstr(d.msg, "at least one"), "empty log list");
}

int main(void)
{
    test_acceptance();
    test_nonuniform();
    test_two_logs();
    test_optional();
    test_unidentifiable();
    test_static();
    test_compare_errors();
    test_meascfg();
    return test_done();
}
