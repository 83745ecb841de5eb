/*
 * Unit tests of simcfg, the `simulation:` block (issue 11): values in SI
 * from their units (hand conversions in the comments), defaults, the
 * damping fill of simcfg_chain(), relative paths, and located errors.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "blocktest.h"
#include "simcfg.h"
#include "testlib.h"

#define PI 3.14159265358979323846

/* The block parser for block_parse(). */
static int parse_fn(struct yamldoc *y, yaml_node_t *node, void *out, struct diag *d)
{
    return simcfg_parse(y, node, out, d);
}

/* Parse the simulation block of text into *s (NULL on error, the message in *d). */
static int parse(const char *text, struct sim_config **s, struct diag *d)
{
    *s = NULL;
    return block_parse(text, "simulation", parse_fn, s, d);
}

/* text is refused at line:col with a message starting with want. */
static void refused(const char *text, int line, int col, const char *want, const char *what)
{
    struct sim_config *s;
    struct diag d;
    int rc = parse(text, &s, &d);

    block_refused(rc, s == NULL, &d, line, col, want, what);
    simcfg_free(s);
}

#define CHAIN2                                                                                     \
    "simulation:\n"                                                                                \
    "  chain:\n"                                                                                   \
    "    - { mass: 2000 kg, inclination: 90, inclination_change: 0, spring: 277310 N/m }\n"        \
    "    - { mass: 45 lbm, inclination: 1.32 rad, inclination_change: 0.25 rad, spring: 4151 "     \
    "N/m, "                                                                                        \
    "friction: 0.3 }\n"

int main(void)
{
    struct sim_config *s;
    struct chain_block b[2];
    struct chain *c;
    struct diag d;
    char buf[64];

    test_ok(parse(CHAIN2
                  "  damping: [300 N*s/m, 10 lbf*s/in]\n  friction: 0.25\n"
                  "  buoyancy_factor: 0.79\n  gravity: 9.81 m/s^2\n"
                  "  block: { still_until: 10 s, accelerate_until: 13 s, acceleration: 1 mm/s^2,"
                  " end: 0.5 min }\n  output_interval: 100 ms\n",
                  &s, &d) == 0 &&
                s != NULL,
            "the thesis-style block parses");
    if (s == NULL) {
        printf("#   %d:%d: %s\n", d.line, d.col, d.msg);
        return test_done();
    }
    test_ok(s->source == SIM_CHAIN_LIST && s->nblocks == 2, "a list of 2 blocks");
    test_abs(s->blocks[0].mass, 2000, 0, "block 0 (deepest, first in the list) 2000 kg");
    /* 45 lbm x 0.45359237 kg/lbm = 20.41165665 kg */
    test_rel(s->blocks[1].mass, 20.41165665, 1e-9, "45 lbm = 20.41165665 kg");
    test_rel(s->blocks[0].incl, PI / 2, 1e-12, "a bare inclination 90 is degrees: pi/2");
    test_abs(s->blocks[1].dincl, 0.25, 1e-15, "inclination_change 0.25 rad");
    test_abs(s->blocks[0].spring, 277310, 0, "spring 277310 N/m");
    test_ok(isnan(s->blocks[0].mu) && s->blocks[1].mu == 0.3,
            "per-block friction only where given");
    test_ok(isnan(s->blocks[0].damping), "damping NAN in the item (the list fills it)");
    test_ok(s->ndamping == 2 && s->damping[0] == 300, "damping list [300, ...]");
    /* 10 lbf*s/in = 10 x 4.4482216152605 N / 0.0254 m = 1751.268352 N*s/m */
    test_rel(s->damping[1], 1751.268352, 1e-8, "10 lbf*s/in = 1751.268 N*s/m");
    test_ok(s->mu_given && s->run.friction.mu == 0.25, "friction 0.25");
    test_ok(s->buoyancy_given && s->run.buoyancy == 0.79, "buoyancy_factor 0.79");
    test_ok(s->gravity_given && s->run.gravity == 9.81, "gravity 9.81");
    test_abs(s->run.bpos.profile.acceleration, 0.001, 1e-18, "1 mm/s^2 = 0.001 m/s^2");
    test_abs(s->run.bpos.profile.still_until, 10, 0, "still_until 10 s");
    test_abs(s->run.bpos.profile.accelerate_until, 13, 0, "accelerate_until 13 s");
    test_abs(s->run.t_end, 30, 1e-12, "end 0.5 min = 30 s");
    test_abs(s->run.output_interval, 0.1, 1e-15, "output_interval 100 ms = 0.1 s");
    test_ok(s->run.bpos.kind == CHAIN_BPOS_PROFILE && s->bpos_file[0] == '\0',
            "a generated block position");
    test_ok(s->line == 2, "the block's line is 2 (its mapping starts there)");

    /* simcfg_chain copies the blocks and fills damping from the list. */
    memcpy(b, s->blocks, sizeof b);
    c = simcfg_chain(s, b, 2, &d);
    test_ok(c != NULL && c->n == 2 && c->block[0].damping == 300 &&
                fabs(c->block[1].damping - 1751.268352) < 1e-5 && c->friction.mu == 0.25,
            "simcfg_chain: blocks with the list's damping and the run's friction");
    chain_free(c);
    diag_clear(&d);
    test_ok(simcfg_chain(s, b, 1, &d) == NULL && strstr(d.msg, "2 values for 1 blocks") != NULL,
            "simcfg_chain: a damping list of the wrong length is refused");
    simcfg_free(s);

    /* Defaults: damping 0 when absent, accelerate_until = still_until. */
    test_ok(parse(CHAIN2 "  block: { still_until: 2 s, end: 5 s }\n", &s, &d) == 0,
            "minimal block");
    if (s != NULL) {
        test_ok(isnan(s->damping_all) && s->ndamping == 0 && !s->mu_given && !s->gravity_given,
                "no damping, friction or gravity given");
        test_abs(s->run.bpos.profile.accelerate_until, 2, 0, "accelerate_until defaults to t0");
        test_abs(s->run.bpos.profile.v0, 0, 0, "initial_velocity defaults to 0");
        memcpy(b, s->blocks, sizeof b);
        c = simcfg_chain(s, b, 2, &d);
        test_ok(c != NULL && c->block[0].damping == 0 && c->block[1].damping == 0,
                "simcfg_chain: damping 0 without a damping key");
        chain_free(c);
    }
    simcfg_free(s);
    test_ok(parse(CHAIN2 "  damping: 50\n  block: { end: 5 s }\n", &s, &d) == 0 && s != NULL &&
                s->damping_all == 50,
            "damping as one number");
    simcfg_free(s);
    test_ok(parse("simulation:\n  chain: lab\n  block: { end: 5 s }\n", &s, &d) == 0 && s != NULL &&
                s->source == SIM_CHAIN_LAB,
            "chain: lab");
    simcfg_free(s);

    /* Relative paths resolve against the design's folder. */
    test_ok(simcfg_relative_path("dir/t.yaml", "log.csv", buf, sizeof buf) == 0 &&
                strcmp(buf, "dir/log.csv") == 0,
            "log.csv next to dir/t.yaml is dir/log.csv");
    test_ok(simcfg_relative_path("t.yaml", "log.csv", buf, sizeof buf) == 0 &&
                strcmp(buf, "log.csv") == 0,
            "a design without a folder keeps the name");
    test_ok(simcfg_relative_path("dir/t.yaml", "/abs/log.csv", buf, sizeof buf) == 0 &&
                strcmp(buf, "/abs/log.csv") == 0,
            "an absolute name is kept");
    test_ok(simcfg_relative_path("dir/t.yaml", "log.csv", buf, 8) < 0, "a name that does not fit");

    /* Errors, located at the value (line:col 1-based). */
    refused(CHAIN2 "  block: { end: 5 s, acceleration: 1e30 m/s^2 }\n", 5, 36,
            "acceleration must be between -100 and 100 m/s^2", "acceleration 1e30 m/s^2");
    refused("simulation:\n  chain:\n    - { mass: 1e-308 kg, inclination: 0, spring: 1 N/m }\n"
            "  block: { end: 5 s }\n",
            3, 15, "mass must be between 0.001 and 1e+06 kg", "block mass 1e-308 kg");
    refused(CHAIN2 "  block: { end: 5 s, initial_velocity: 11 m/s }\n", 5, 40,
            "initial_velocity must be between -10 and 10 m/s", "initial_velocity 11 m/s");
    refused(CHAIN2 "  block: { still_until: 3 s }\n", 5, 10, "block needs an end time",
            "a block without an end");
    refused(CHAIN2 "  block: { still_until: 3 s, accelerate_until: 2 s, end: 5 s }\n", 5, 10,
            "block: accelerate_until (2 s) must not come before still_until (3 s)",
            "accelerate_until before still_until");
    refused(CHAIN2 "  damping: [1, 2, 3]\n  block: { end: 5 s }\n", 5, 12,
            "damping list has 3 values for 2 blocks", "a damping list of the wrong length");
    refused(CHAIN2 "  block: { end: 5 s }\n  stepper: rk9\n", 6, 12, "unknown stepper 'rk9'",
            "an unknown stepper");
    refused(CHAIN2 "  block: { end: 5 s }\n  friction: { law: coulomb, mu: 2.5 }\n", 6, 33,
            "mu must be between", "friction mu 2.5 (above SIMCFG_MAX_MU 2)");
    refused("simulation:\n  chain: []\n  block: { end: 5 s }\n", 2, 10,
            "chain needs between 1 and ", "an empty chain list");
    refused(CHAIN2 "  damping: []\n  block: { end: 5 s }\n", 5, 12,
            "damping list needs between 1 and ", "an empty damping list");
    simcfg_free(NULL);
    test_ok(1, "simcfg_free(NULL) is a no-op");
    return test_done();
}
