/*
 * Unit tests of the lab chain as built from the design (chainbuild, issue
 * 12): the block order of `chain: lab` and the static reading of the C-47
 * lab chain.  The expected values come from tests/unit/c47-lab-static.py,
 * which lays the chain out from the sized profile and solves thesis eqs.
 * (59)/(63) on its own (its output is quoted next to each check).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chain.h"
#include "check.h"
#include "design.h"
#include "job.h"
#include "scale.h"
#include "simcfg.h"
#include "testlib.h"

#ifndef SRCDIR
#define SRCDIR "."
#endif

/* Printed to two decimals by the script: half a unit of the last place. */
#define HKL_TOL 0.005

/* The lab chain of tests/data/sim/c47-lab.yaml: right order vs reversed. */
static void test_lab_order(void)
{
    struct diag d = {0};
    struct job j;
    struct chain *c = NULL;
    double F[16];
    size_t k;

    /* the job sizes the design and builds the chain from its chosen pair */
    if (!test_ok(job_load(&j, SRCDIR "/tests/data/sim/c47-lab.yaml", NULL, &d) == 0 &&
                     j.des->sim != NULL,
                 "C-47 lab design loads")) {
        job_free(&j);
        return;
    }
    if (!test_ok(job_chain(&j, 0, NAN, &c, &d) == 0 && c->n == 5,
                 "chain: lab builds counterweight + 4 blocks")) {
        job_free(&j);
        return;
    }
    /* deepest first: inclination grows down the build-up, so the block above the
       counterweight is the steepest (the reversed chain has it the flattest) */
    for (k = 2; k < c->n; k++)
        test_ok(c->block[k].incl < c->block[k - 1].incl, "blocks deepest first (incl falls upward)");
    chain_static_forces(c, CHAIN_INIT_STATIC, F);
    /* c47-lab-static.py: counterweight F/9.8 kg: right order 2071.00 N, reversed 2082.23 N */
    test_abs(F[c->n - 1], 2071.00, HKL_TOL, "static HKL, Appendix D counterweight mass");
    /* the counterweight fixed at the lab lower force F = 1430.40 N (mass F / g), frictionless
       wires: c47-lab-static.py right order 2069.41 N, reversed 2080.64 N (issue 12 item 3) */
    c->block[0].mass = 1430.399671 / c->gravity;
    chain_static_forces(c, CHAIN_INIT_STATIC, F);
    test_abs(F[c->n - 1], 2069.41, HKL_TOL, "static HKL, counterweight pulling F");
    chain_free(c);
    job_free(&j);
}

/* designs/c47-buildup.yaml with `lab.scaling: law` (read from the file, the key inserted). */
static struct design *c47_law(const char *law, struct diag *d)
{
    char buf[16384], text[17000];
    FILE *fp = fopen(SRCDIR "/designs/c47-buildup.yaml", "r");
    size_t n = fp != NULL ? fread(buf, 1, sizeof buf - 1, fp) : 0;
    char *lab;

    if (fp != NULL)
        fclose(fp);
    buf[n] = 0;
    lab = strstr(buf, "\nlab:\n");
    if (lab == NULL)
        return NULL;
    lab[5] = 0;
    snprintf(text, sizeof text, "%s\n  scaling: %s\n%s", buf, law, lab + 6);
    return design_parse(SRCDIR "/designs/c47-buildup.yaml", text, strlen(text), d);
}

/* lab.scaling: froude on the C-47 design (issue 12 "must show"). */
static void test_froude(void)
{
    struct diag d = {0};
    struct design *des = c47_law("froude", &d);
    struct scale_result *r = des != NULL ? scale_design(des, DRAG_SOFT_STRING, &d) : NULL;
    const struct scale_chain *ch;
    double f = 668.0 / 10.0;

    if (!test_ok(r != NULL, "C-47 sizes under froude")) {
        design_free(des);
        return;
    }
    test_ok(r->law == SCALE_LAW_FROUDE, "lab.scaling: froude is read");
    /* lengths / f: 30 m / 66.8 = 0.449102 m */
    test_rel(r->trip_distance, 30.0 / f, 1e-12, "froude trip distance 30 m / f");
    test_abs(r->trip_distance, 0.4491, 5e-5, "froude trip 0.4491 m");
    /* velocity / sqrt f: 0.1 / sqrt(66.8) = 0.0122352 m/s; time / sqrt f: 300 s -> 36.705 s */
    test_abs(r->trip_velocity, 0.012235, 5e-7, "froude trip velocity 0.012235 m/s");
    test_rel(r->trip_duration, 300 / sqrt(f), 1e-12, "froude trip 300 s / sqrt f");
    /* K = E A / L kept: 220 GPa x pi/4 (2.375^2 - 1.995^2) in^2 (841.4 mm^2) / 668 m
       = 277120 N/m end to end (SIMILITUDE figure) */
    test_rel(r->cand[0].lab.stiffness, 277120, 1e-3, "froude lab stiffness 277120 N/m (0.1 %)");
    /* 3-1/2 DP 9.50 chain: 5 blocks in the API drift 4.655 in (issue 13), 4 springs of 4 K */
    ch = &r->cand[0].chain[2];
    test_rel(ch->spring_stiffness, 4 * 277120, 1e-3, "froude springs 1108480 N/m each");
    test_ok(ch->rigid_links, "froude springs are near-rigid links");
    /* the wirelines stand for the string above / below: E A / L kept */
    test_rel(ch->wire_upper_stiffness, 220e9 * 841.4e-6 / 740.5, 1e-3, "froude upper wire K");
    scale_result_free(r);
    design_free(des);
    /* thesis (default and explicit) keeps Appendix D: v / f, K / f */
    des = c47_law("thesis", &d);
    r = des != NULL ? scale_design(des, DRAG_SOFT_STRING, &d) : NULL;
    if (test_ok(r != NULL, "C-47 sizes under thesis")) {
        test_rel(r->trip_velocity, 0.1 / f, 1e-12, "thesis trip velocity 0.1 / f");
        test_rel(r->trip_duration, 300, 1e-12, "thesis trip 300 s");
        test_rel(r->cand[0].lab.stiffness, 277120.4442 / f, 1e-6, "thesis K_lab 4148.5 N/m");
        test_ok(!r->cand[0].chain[2].rigid_links, "thesis springs are springs");
    }
    scale_result_free(r);
    design_free(des);
    des = c47_law("frowde", &d);
    test_ok(des == NULL && strstr(d.msg, "froude") != NULL, "unknown law names the nearest");
    design_free(des);
}

/* The law's factors (field / lab) at f = 4: thesis 1, 4, 4; froude 2, 1, 1. */
static void test_law_factors(void)
{
    struct scale_law_factors t, fr;

    scale_law_factors(SCALE_LAW_THESIS, 4, &t);
    scale_law_factors(SCALE_LAW_FROUDE, 4, &fr);
    test_ok(t.time == 1 && t.velocity == 4 && t.acceleration == 4 && t.stiffness == 4 &&
                t.damping == 4,
            "thesis factors");
    test_ok(fr.time == 2 && fr.velocity == 2 && fr.acceleration == 1 && fr.stiffness == 1 &&
                fr.damping == 2 && fr.force == 4,
            "froude factors");
}

int main(void)
{
    test_lab_order();
    test_froude();
    test_law_factors();
    return test_done();
}
