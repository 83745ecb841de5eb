/* The cost of a chain run, estimated before integrating (see simcost.h). */
#include "simcost.h"

#include <math.h>
#include <stdio.h>

#include "chain.h"

/* Record rate r (1/s) as the fastest so far, set by key with text why. */
static void faster(struct simcost *e, double *rate, double r, const char *key, const char *fmt,
                   double v)
{
    if (!(r > *rate))
        return;
    *rate = r;
    e->limit = key;
    snprintf(e->why, sizeof e->why, fmt, v);
}

/* The fastest rate (1/s) in c, recording which key sets it. */
static double fastest_rate(const struct chain *c, struct simcost *e)
{
    const struct chain_friction *f = &c->friction;
    double rate = 0, g = c->buoyancy * c->gravity;
    size_t k;

    for (k = 0; k < c->n; k++) {
        const struct chain_block *b = &c->block[k];
        double below = k > 0 ? c->block[k - 1].spring : 0, mu = isnan(b->mu) ? f->mu : b->mu;

        if (!(b->mass > 0))
            continue;
        faster(e, &rate, sqrt(2 * (below + b->spring) / b->mass), "simulation.chain spring",
               "a spring of %g N/m", b->spring > below ? b->spring : below);
        faster(e, &rate, b->damping / b->mass, "simulation.damping", "damping %g N*s/m",
               b->damping);
        if (f->law == CHAIN_LAW_COULOMB || f->law == CHAIN_LAW_STRIBECK)
            faster(e, &rate, fabs(mu) * g * f->k_tanh, "simulation.friction.k_tanh",
                   "k_tanh %g s/m", f->k_tanh);
        if (f->law == CHAIN_LAW_STRIBECK)
            faster(e, &rate, fabs(f->mu_break) * g * f->cv, "simulation.friction.cv", "cv %g s/m",
                   f->cv);
        if (f->law == CHAIN_LAW_COULOMB_VISCOUS)
            faster(e, &rate, fabs(mu) * g * f->k_sat, "simulation.friction.k_sat",
                   "k_sat %g s/m", f->k_sat);
        if (f->law == CHAIN_LAW_VISCOUS || f->law == CHAIN_LAW_STRIBECK)
            faster(e, &rate, f->viscous / b->mass, "simulation.friction.viscous",
                   "viscous %g N*s/m", f->viscous);
    }
    return rate;
}

void simcost_estimate(const struct chain *c, struct simcost *e)
{
    double span = chain_t_end(c) - chain_t_start(c), rate, steps, hold, out;

    e->limit = "simulation.block.end";
    snprintf(e->why, sizeof e->why, "%g s of simulated time", span);
    if (!(span > 0)) {
        e->block_steps = 0;
        e->h = 0;
        return;
    }
    /* The implicit stepper's step follows the load, not the stiffest rate. */
    rate = chain_stepper_resolve(c) == CHAIN_STEPPER_IMPLICIT ? 0 : fastest_rate(c, e);
    e->h = rate > 0 ? 2 / rate : span;
    steps = span / e->h;
    /* Every output row and (stepwise) every hold restart costs at least a step. */
    out = c->output_interval > 0 ? span / c->output_interval : 0;
    hold = c->motion == CHAIN_MOTION_STEPWISE && c->hold_interval > 0 ? span / c->hold_interval
                                                                       : 0;
    if (out > steps) {
        steps = out;
        e->limit = "simulation.output_interval";
        snprintf(e->why, sizeof e->why, "an output every %g s", c->output_interval);
    }
    if (hold > steps) {
        steps = hold;
        e->limit = "simulation.hold_interval";
        snprintf(e->why, sizeof e->why, "a restart every %g s", c->hold_interval);
    }
    e->block_steps = steps * (double)c->n;
}

int simcost_check(const struct chain *c, double budget, struct diag *d)
{
    struct simcost e;

    if (!(budget > 0))
        budget = SIMCOST_DEFAULT_BUDGET;
    simcost_estimate(c, &e);
    if (!(e.block_steps <= budget))
        return diag_set(d, EXIT_BAD_INPUT, NULL, 0, 0,
                        "the simulation would take about %.2g block-steps (%zu blocks, steps of "
                        "%.2g s over %g s), over the budget of %.2g: %s (%s) sets the cost; "
                        "change it or raise the budget with --budget",
                        e.block_steps, c->n, e.h, chain_t_end(c) - chain_t_start(c), budget,
                        e.limit, e.why);
    return 0;
}
