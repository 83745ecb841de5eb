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

#include "chain.h"
#include "chainbuild.h"
#include "design.h"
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
    struct design *des = design_load(SRCDIR "/tests/data/sim/c47-lab.yaml", &d);
    struct chain *c = NULL;
    double F[16];
    size_t k;

    if (!test_ok(des != NULL && des->sim != NULL, "C-47 lab design loads")) {
        design_free(des);
        return;
    }
    if (!test_ok(chainbuild_from_design(des, des->sim, 0, NAN, &c, &d) == 0 && c->n == 5,
                 "chain: lab builds counterweight + 4 blocks")) {
        design_free(des);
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
    design_free(des);
}

int main(void)
{
    test_lab_order();
    return test_done();
}
