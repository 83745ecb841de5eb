/*
 * The rig model (issue 12): what the lab rig as designed reads.  A static
 * solution of the designed lab chain pulled out: the counterweight over its
 * rigging, the lower wireline round the transition pipe (a capstan) and up
 * the bent pipe to the deepest block, the rigid blocks in order (thesis
 * eqs. 59/63), the springs between them and the upper wireline to the top
 * of the bent pipe, each wire and spring with its own contact where it
 * bends (a weightless capstan, T_top = T_bottom e^(mu |dtheta|)).
 *
 * The Appendix D figures (scale.h: lab forces = field / f, counterweight =
 * lower force / g) stay what they are; the rig model's figures sit beside
 * them under their own names: the counterweight to order so that the rig's
 * lower force is the target, and the upper force the winch then reads.
 * Pure: numbers in, numbers out.
 */
#ifndef BENDRIG_RIG_H
#define BENDRIG_RIG_H

#include <stddef.h>

#include "scale.h"

/* Choices of the rig model. */
struct rig_options {
    double wire_mu;    /* friction of wires and springs on the casing; NAN = the design's */
    double cw_tension; /* N, wire tension at the counterweight; NAN = size it (target lower) */
};

/* The rig model's reading of one (field candidate, chain pipe) pair.  SI. */
struct rig_reading {
    double target_lower, target_upper; /* field / f (the Appendix D lab forces) [N] */
    double transition_angle;           /* transition pipe bend, 90 deg - lab end inclination */
    double capstan;                    /* e^(mu beta) of the lower wire in the transition pipe */
    double cw_tension;                 /* wire tension at the counterweight [N] */
    double cw_mass;                    /* counterweight to order over the rigging [kg] */
    double lower;                      /* rig's lower force, at the deepest block [N] */
    double upper;                      /* predicted reading: tension at the bent pipe's top [N] */
    double gap;                        /* upper / target_upper - 1 */
    double side_blocks;                /* side force the blocks carry, sum |N| [N] */
    double side_springs;               /* ... the springs */
    double side_wires;                 /* ... the wirelines inside the bent pipe */
};

/*
 * Read candidate cand with chain pipe chain of sizing r (r->friction is the
 * design's friction, r->field_gravity the lab's g, r->cw_gravity turns the
 * counterweight tension into a mass).  o NULL = defaults.  Returns 0, or -1
 * when the pair has no blocks or the indices are out of range.
 */
int rig_read(const struct scale_result *r, size_t cand, size_t chain, const struct rig_options *o,
             struct rig_reading *out);

#endif
