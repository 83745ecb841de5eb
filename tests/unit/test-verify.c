/*
 * Unit tests of the verification runs (verify.c, issue 12) on the shipped
 * C-47 design.  The static figures come from tests/unit/c47-verify-static.py,
 * which lays both chains out from `bendrig size --format json` and solves
 * thesis eqs. (59)/(63) on its own (its output is quoted next to each
 * check); the frictionless field string is checked against the closed form
 * F_lower + Bf w g dTVD; the trips against the laws' closed forms.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chain.h"
#include "job.h"
#include "scale.h"
#include "testlib.h"
#include "verify.h"

#ifndef SRCDIR
#define SRCDIR "."
#endif

/* Printed to two decimals by the script: half a unit of the last place. */
#define HKL_TOL 0.005

/* The top spring force of c at rest (N), and its deepest spring's in *bottom. */
static double static_top(const struct chain *c, double *bottom)
{
    double *F = malloc(c->n * sizeof *F), top;

    chain_static_forces(c, CHAIN_INIT_STATIC, F);
    top = F[c->n - 1];
    if (bottom != NULL)
        *bottom = F[0];
    free(F);
    return top;
}

/* The field string: joints, the lumped string below, static HKL with and without friction. */
static void test_field(struct job *j, const struct verify_opts *o)
{
    struct scale_result *r = j->size;
    struct diag d = {0};
    double lower = r->cand[0].field.f.lower, bottom, keep = r->friction;
    struct chain *c = verify_field_chain(r, 0, o, &d);

    if (!test_ok(c != NULL, "field chain builds"))
        return;
    test_ok(c->n == 74, "73 joints of 9.15 m and the string below");
    /* the lumped block carries the string below's mass: 2929.1 m of 4.85 ppf */
    test_rel(c->block[0].mass, 2929.1 * 4.85 * 1.488164, 1e-6, "lumped block: mass below");
    test_rel(static_top(c, &bottom), 149495.76, HKL_TOL / 149495.76,
             "field static HKL (c47-verify-static.py 149495.76 N)");
    test_rel(bottom, lower, 0.005, "lumped block gives the sized lower force within 0.5 %");
    chain_free(c);
    /* frictionless: F_lower + Bf w g dTVD (script: fine integral 128210.74 N, chain 128211.64) */
    r->friction = 0;
    c = verify_field_chain(r, 0, o, &d);
    r->friction = keep;
    if (!test_ok(c != NULL, "frictionless field chain builds"))
        return;
    test_rel(static_top(c, NULL), 128210.74, 1e-4, "frictionless: F_lower + Bf w g dTVD");
    /* the script's midpoint means (4000 points per joint) differ from the exact ones by 0.006 N */
    test_abs(static_top(c, NULL), 128211.64, 0.01, "frictionless chain (script)");
    chain_free(c);
}

/* The designed lab chain under each law, with the springs' and wires' contact: the
   counterweight to order over the transition pipe's capstan and, under froude, the inertia
   trolley (c47-verify-static.py, "lab as ordered"). */
static void test_lab(struct job *j, const struct verify_opts *o)
{
    static const double want[SCALE_LAW_COUNT] = {2252.03, 2248.74};  /* c47-verify-static.py */
    static const double inertia[SCALE_LAW_COUNT] = {145.7800, 316.4829}; /* ... */
    struct diag d = {0};
    int law;

    for (law = 0; law < SCALE_LAW_COUNT; law++) {
        const struct scale_result *r = job_size_law(j, (enum scale_law)law);
        struct chain *c;
        if (!test_ok(r != NULL && r->law == (enum scale_law)law, "sizing under the law"))
            continue;
        c = verify_lab_chain(r, (size_t)j->cand, (size_t)j->chain, o, &d);
        if (!test_ok(c != NULL && c->n == 6, "lab chain: counterweight + 5 blocks"))
            continue;
        test_abs(static_top(c, NULL), want[law], HKL_TOL, "lab static HKL with contact (script)");
        test_abs(c->block[0].mass, inertia[law], 1e-4,
                 law == SCALE_LAW_FROUDE
                     ? "froude: capstan (counterweight + trolley) = the string below / f (script)"
                     : "thesis: capstan x the counterweight to order (script)");
        chain_free(c);
    }
}

/*
 * The rise of the rig's lower end against the closed form of one mass M on a spring K whose
 * top accelerates at a for T s from rest: the extra spring force is M a (1 - cos w t) during
 * the ramp and 2 M a sin(w T / 2) sin(w (t - T / 2)) after it (w = sqrt(K / M)), so its peak
 * is 2 M a sin(w T / 2) (w T < pi) or 2 M a.  M is the string below's mass / f, computed here
 * from the catalog weight (4.85 lb/ft x 1.488164 kg/m per lb/ft over 2929.1 m / 66.8), not by
 * the sizing: the froude lab chain's lower block (counterweight as ordered and trolley) alone
 * on the lower wire, frictionless, run over the froude lab trip.
 */
static void test_rise_closed_form(struct job *j, const struct verify_opts *o)
{
    const struct scale_result *r = job_size_law(j, SCALE_LAW_FROUDE);
    struct diag d = {0};
    struct chain *lab = verify_lab_chain(r, (size_t)j->cand, (size_t)j->chain, o, &d), *c;
    double M = 4.85 * 1.488164 * (1829.5 + 1099.6) / 66.8, K = 5000, a, T, w, want;
    struct chain_ws *ws;
    struct chain_result *res;

    if (!test_ok(lab != NULL && (c = chain_alloc(1)) != NULL, "one-mass chain"))
        return;
    c->block[0] = lab->block[0];
    c->block[0].spring = K;
    c->block[0].mu = 0;
    c->bpos.profile = lab->bpos.profile;
    c->t_end = lab->t_end;
    c->output_interval = 0.001;
    c->stepper = CHAIN_STEPPER_RK8PD;
    a = c->bpos.profile.acceleration;
    T = c->bpos.profile.accelerate_until - c->bpos.profile.still_until;
    w = sqrt(K / M);
    want = w * T < 3.14159265358979 ? 2 * M * a * sin(w * T / 2) : 2 * M * a;
    ws = chain_ws_alloc(1);
    res = chain_result_alloc(c);
    if (test_ok(ws && res && chain_run(c, ws, res, &d) == 0, "one-mass run"))
        test_rel(res->hkl_peak - res->hkl_static, want, 2e-4,
                 "rig's lower end: rise 2 M a sin(w T / 2), M the string below / f");
    chain_result_free(res);
    chain_ws_free(ws);
    chain_free(c);
    chain_free(lab);
}

/* The trips: field 30 m at 0.1 m/s; froude times and velocity / sqrt f, distance / f. */
static void test_trip(struct job *j)
{
    const struct scale_result *th = job_size_law(j, SCALE_LAW_THESIS);
    const struct scale_result *fr = job_size_law(j, SCALE_LAW_FROUDE);
    struct chain_profile p;
    double end, sf = sqrt(66.8);

    verify_trip(th, 0, &p, &end);
    /* still 2 s, 3 s to 0.1 m/s (0.15 m), then 29.85 m at 0.1 m/s */
    test_rel(end, 2 + 3 + 29.85 / 0.1, 1e-12, "field trip ends at 303.5 s");
    test_rel(chain_profile_bpos(&p, end), 30, 1e-12, "field trip 30 m");
    verify_trip(fr, 1, &p, &end);
    test_rel(end, 303.5 / sf, 1e-12, "froude lab trip: time / sqrt f");
    test_rel(p.acceleration, 0.1 / 3, 1e-12, "froude: acceleration kept");
    test_rel(p.acceleration * (p.accelerate_until - p.still_until), 0.1 / sf, 1e-12,
             "froude: velocity / sqrt f (0.012235 m/s)");
    test_rel(chain_profile_bpos(&p, end), 30 / 66.8, 1e-12, "froude: trip / f");
    verify_trip(th, 1, &p, &end);
    test_rel(end, 303.5, 1e-12, "thesis lab trip: time kept");
    test_rel(chain_profile_bpos(&p, end), 30 / 66.8, 1e-12, "thesis: trip / f");
}

/* The fidelity figures of issue 12 on the recommended pair. */
static void test_fidelity(const struct job *j)
{
    const struct verify_result *th = &j->verify[SCALE_LAW_THESIS];
    const struct verify_result *fr = &j->verify[SCALE_LAW_FROUDE];
    const struct verify_result *tr = &j->verify_trolley;

    test_ok(j->verified == 3u && th->n == fr->n && th->n > 3000, "both laws, one sample grid");
    test_rel(fr->lab_scaled.hkl_static, fr->lab.hkl_static * 66.8, 1e-12, "scaled back x f");
    test_rel(fr->time_factor, sqrt(66.8), 1e-12, "froude time factor sqrt f");
    test_ok(fabs(fr->error.hkl_static) < 0.02, "froude: static within 2 %");
    test_ok(fabs(fr->error.peak) < 0.02, "froude: peak within 2 %");
    /* with the inertia trolley the rig's lower end carries the string below / f */
    test_ok(fr->part.kind == VERIFY_INERTIA_TROLLEY && tr->n == 0,
            "froude: an inertia trolley by default, no what-if run");
    test_ok(fr->rise_ratio >= 0.8 && fr->rise_ratio <= 1.25, "froude rig: rise ratio 0.8-1.25");
    test_ok(fr->error.dynamic < th->error.dynamic, "froude: smaller dynamic-part RMS than thesis");
    test_ok(th->rise_ratio > 0 && th->rise_ratio < 0.05, "thesis: rise ratio about 1 / f");
}

/* lab.inertia none: the hanging counterweight alone carries half the inertia (rise ~0.5). */
static void test_hanging_only(struct job *j, struct verify_opts *o)
{
    struct chain_result *field = NULL;
    struct verify_result v;
    struct diag d = {0};

    o->inertia = VERIFY_INERTIA_NONE;
    memset(&v, 0, sizeof v);
    if (test_ok(verify_run(job_size_law(j, SCALE_LAW_FROUDE), (size_t)j->cand, (size_t)j->chain,
                           o, &field, &v, &d) == 0,
                "froude without the inertia part runs"))
        test_ok(v.rise_ratio > 0.4 && v.rise_ratio < 0.6 && v.part.kind == VERIFY_INERTIA_NONE,
                "froude without the inertia part: rise ratio about 0.5 (145.0 of 316.5 kg)");
    o->inertia = VERIFY_INERTIA_AUTO;
    verify_result_free(&v);
    chain_result_free(field);
}

int main(void)
{
    struct job_opts jo;
    struct job j;
    struct verify_opts o;
    struct diag d = {0};

    job_opts_init(&jo);
    if (!test_ok(job_load(&j, SRCDIR "/designs/c47-buildup.yaml", &jo, &d) == 0 &&
                     job_run(&j, JOB_VERIFY, &d) == 0,
                 "C-47 verifies")) {
        fprintf(stderr, "%s\n", d.msg);
        job_free(&j);
        return test_done();
    }
    verify_opts_init(&o);
    o.length_above = 740.5;
    o.length_below = 1829.5 + 1099.6;
    test_field(&j, &o);
    test_lab(&j, &o);
    test_trip(&j);
    test_fidelity(&j);
    test_rise_closed_form(&j, &o);
    test_hanging_only(&j, &o);
    job_free(&j);
    return test_done();
}
