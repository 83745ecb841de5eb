/* A chain's description: its names, and making, copying and freeing one (see chaindef.h). */
#include "chaindef.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "names.h"

const char *const chain_law_names[CHAIN_LAW_COUNT + 1] = {
    "resisting", "coulomb", "stribeck", "viscous", "coulomb-viscous", NULL,
};

const char *const chain_stepper_names[CHAIN_STEPPER_COUNT + 1] = {
    "rkf45", "rkck", "rk8pd", "rk4", "msadams", "implicit", "auto", NULL,
};

const char *chain_law_name(enum chain_law law)
{
    return (unsigned)law < CHAIN_LAW_COUNT ? chain_law_names[law] : "?";
}

const char *chain_stepper_name(enum chain_stepper s)
{
    return (unsigned)s < CHAIN_STEPPER_COUNT ? chain_stepper_names[s] : "?";
}

int chain_law_parse(const char *s, enum chain_law *law)
{
    int i = names_index(chain_law_names, CHAIN_LAW_COUNT, s);

    if (i >= 0)
        *law = (enum chain_law)i;
    return i < 0 ? -1 : 0;
}

int chain_stepper_parse(const char *s, enum chain_stepper *s_out)
{
    int i = names_index(chain_stepper_names, CHAIN_STEPPER_COUNT, s);

    if (i >= 0)
        *s_out = (enum chain_stepper)i;
    return i < 0 ? -1 : 0;
}

/* ---- The chain ---- */

struct chain *chain_alloc(size_t n)
{
    struct chain *c;
    size_t k;

    if (n == 0 || n > CHAIN_MAX_BLOCKS)
        return NULL;
    c = calloc(1, sizeof *c);
    if (c == NULL)
        return NULL;
    c->block = calloc(n, sizeof *c->block);
    if (c->block == NULL) {
        free(c);
        return NULL;
    }
    c->n = n;
    for (k = 0; k < n; k++)
        c->block[k].mu = NAN;
    c->friction.law = CHAIN_LAW_RESISTING;
    c->friction.mu = 0.25;
    c->friction.mu_break = NAN;
    c->friction.cv = CHAIN_DEFAULT_STRIBECK_CV;
    c->friction.k_tanh = CHAIN_DEFAULT_K_TANH;
    c->friction.k_sat = CHAIN_DEFAULT_K_SAT;
    c->friction.stoch_frequency = CHAIN_DEFAULT_STOCH_FREQ;
    c->buoyancy = 1.0;
    c->gravity = 9.81;
    c->bpos.kind = CHAIN_BPOS_PROFILE;
    c->motion = CHAIN_MOTION_CONTINUOUS;
    c->init = CHAIN_INIT_STATIC;
    c->t_end = NAN;
    c->output_interval = CHAIN_DEFAULT_OUTPUT;
    c->hold_interval = NAN;
    c->rel_tol = NAN;
    c->abs_tol = NAN;
    c->stepper = CHAIN_STEPPER_AUTO;
    return c;
}

void chain_free(struct chain *c)
{
    if (c == NULL)
        return;
    free(c->block);
    free(c->bpos.t);
    free(c->bpos.pos);
    free(c);
}

struct chain *chain_copy(const struct chain *c)
{
    struct chain *k = chain_alloc(c->n);
    struct chain_block *blocks;

    if (k == NULL)
        return NULL;
    blocks = k->block;
    *k = *c;
    k->block = blocks;
    memcpy(k->block, c->block, c->n * sizeof *c->block);
    k->bpos.t = k->bpos.pos = NULL;
    if (c->bpos.t != NULL) {
        enum chain_bpos_kind kind = c->bpos.kind;
        if (chain_set_samples(k, c->bpos.t, c->bpos.pos, c->bpos.n) != 0) {
            chain_free(k);
            return NULL;
        }
        k->bpos.kind = kind;
    }
    return k;
}

int chain_set_samples(struct chain *c, const double *t, const double *pos, size_t n)
{
    double *nt = malloc((n ? n : 1) * sizeof *nt), *np = malloc((n ? n : 1) * sizeof *np);

    if (nt == NULL || np == NULL) {
        free(nt);
        free(np);
        return -1;
    }
    memcpy(nt, t, n * sizeof *nt);
    memcpy(np, pos, n * sizeof *np);
    free(c->bpos.t);
    free(c->bpos.pos);
    c->bpos.t = nt;
    c->bpos.pos = np;
    c->bpos.n = n;
    c->bpos.kind = CHAIN_BPOS_SAMPLED;
    return 0;
}
