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
struct sim_config;

/*
 * Build the chain the simulation block asks for (`chain: field`, `chain:
 * lab` or its own list of blocks), or the field string when field is set
 * (--field), with joint length joint (m; NAN = the block's joint_length).
 * des may be NULL, which is an error unless the block lists its blocks.
 * Returns 0 with a new chain in *out (caller frees), or -1 with d set.
 */
int chainbuild_from_design(const struct design *des, const struct sim_config *sim, int field,
                           double joint, struct chain **out, struct diag *d);

#endif
