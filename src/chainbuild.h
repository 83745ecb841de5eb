/*
 * Chains built from a design: the field string discretised one block per
 * joint along the survey, or the lab chain sized from the design (issue 5).
 * The design supplies the geometry and the pipes; the simulation block the
 * run settings (friction law, damping, block motion).
 */
#ifndef BENDRIG_CHAINBUILD_H
#define BENDRIG_CHAINBUILD_H

#include "chain.h"
#include "diag.h"

struct design;
struct scale_result;
struct sim_config;

/* The sized pair a lab chain is built from: candidate cand, chain pipe chain of size. */
struct chainbuild_pair {
    const struct scale_result *size; /* borrowed */
    long cand, chain;                /* in range of size */
};

/*
 * Build the chain the simulation block asks for (`chain: field`, `chain:
 * lab` or its own list of blocks), or the field string when field is set
 * (--field), with joint length joint (m; NAN = the block's joint_length).
 * `chain: lab` takes the pair lab (from the caller's sizing; never re-sized).
 * des may be NULL (or have no survey), which is an error unless the block
 * lists its blocks.
 * Returns 0 with a new chain in *out (caller frees), or -1 with d set.
 */
int chainbuild_from_design(const struct design *des, const struct sim_config *sim, int field,
                           double joint, const struct chainbuild_pair *lab, struct chain **out,
                           struct diag *d);

/*
 * The lab chain of the sized pair lab as blocks, deepest first (the
 * counterweight, then the rigid blocks with the springs and wires above
 * them); *n gets the count.  Returns a new array (caller frees), or NULL
 * with d set.
 */
struct chain_block *chainbuild_lab_blocks(const struct chainbuild_pair *lab, size_t *n,
                                          struct diag *d);

#endif
