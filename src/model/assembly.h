/*
 * The rig as built: one assembly per chosen (field pipe, chain pipe) pair,
 * made once from the sizing (scale.h), the rig model (rig.h) and the
 * drawing's geometry (layoutgeom.h).  Every writer of the rig reads it: the
 * bill of materials, the drawing (PDF, DXF), the report and spreadsheet,
 * and `simulate` with `chain: lab`, so they order, draw and simulate the
 * same parts.
 *
 * - One counterweight to order: the rig model's (the lower force through
 *   the transition pipe's capstan) where it applies, else Appendix D's lower
 *   force / g.  The spreadsheet's lower force / g stays in the sizing
 *   (scale_candidate.lab.counterweight) under its own name; it is not a part.
 * - Wirelines from the drawn route: the upper from the top block up the bent
 *   pipe, over the scaffold and surface pulleys to the winch; the lower from
 *   the deepest block through the transition and horizontal pipes over the
 *   counterweight pulley down to the mass block (layout_geom_wires).  The
 *   rope to buy is that route plus the wireline allowance (at least the drawn
 *   length, at most that plus the allowance); its own stiffness is the
 *   rope's at the drawn length.
 * - Springs as bought: rate, free length, loaded length and the most it may
 *   stretch, rated load with a margin, wire and coil diameters (the
 *   inter-block springs pass the casing's drift), end fittings.
 *
 * Pure: numbers in, numbers out; the geometry comes from layoutgeom.c.
 */
#ifndef BENDRIG_ASSEMBLY_H
#define BENDRIG_ASSEMBLY_H

#include <stddef.h>

#include "layoutgeom.h"
#include "rig.h"
#include "scale.h"

/*
 * Helical extension springs (closed-coil, hooked or looped ends), sized for
 * their rated load: Wahl-corrected shear stress tau = K_w 8 F D / (pi d^3)
 * at most ASSEMBLY_SPRING_TAU of the wire's strength, K_w = (4C - 1) /
 * (4C - 4) + 0.615 / C for the spring index C = D / d (Wahl 1963, Mechanical
 * Springs, eq. 2.8); the rate k = G d^4 / (8 D^3 n) of n active coils
 * (Shigley's Mechanical Engineering Design, eq. 10-9), G of spring steel.
 * The rated load is the largest load times ASSEMBLY_SPRING_MARGIN; the
 * most a spring may stretch is rated load / rate.  An inter-block spring
 * travels the bend inside the casing: its coil OD is at most the casing's
 * drift less twice the least clearance.
 */
#define ASSEMBLY_SPRING_MARGIN 1.25 /* rated load over the largest load */
#define ASSEMBLY_SPRING_INDEX 8.0   /* C = D / d, the usual 6 to 10 */
#define ASSEMBLY_SPRING_G 79.3e9    /* Pa, shear modulus of music wire (ASTM A228) */
#define ASSEMBLY_SPRING_UTS 1.6e9   /* Pa, tensile strength of music wire about 6 mm */
#define ASSEMBLY_SPRING_TAU 0.45    /* allowed shear stress over UTS (extension springs) */
#define ASSEMBLY_SPRING_HOOKS 2.0   /* coil diameters the two end hooks add to the length */
#define ASSEMBLY_MAX_TACKLE 8       /* most parts of a tackle proposed for a spring */

/* One spring as bought. */
struct assembly_spring {
    int fitted;          /* 0: no such spring in this rig (rope alone, or no springs) */
    double rate;         /* N/m */
    double free_length;  /* body and hooks, unloaded [m] */
    double load;         /* largest load it carries [N] */
    double loaded_length; /* free length + load / rate [m] */
    double rated_load;   /* load x ASSEMBLY_SPRING_MARGIN [N] */
    double max_length;   /* free length + rated load / rate: the most it may stretch to [m] */
    double wire_d;       /* wire diameter [m] */
    double coil_od;      /* coil outside diameter [m] */
    double od_max;       /* most coil OD it may have [m]; INFINITY outside the casing */
    int coils;           /* active coils */
    double room;         /* length the drawing has for it loaded [m]; INFINITY = no limit */
    int fits;            /* loaded length <= room and coil OD <= od_max */
    int tackle;          /* when it does not fit: the least t (2 to ASSEMBLY_MAX_TACKLE) of a
                            1:t tackle, the wire on its fast line, whose spring (t^2 the rate,
                            t the load, 1/t the stretch) would fit; 0 = none would */
};

/* The rig of one pair as built.  SI throughout. */
struct assembly {
    int ok;                      /* 0 when not built (no pair) */
    size_t cand, chain;          /* indices into the sizing's cand[] and chain_pipe[] */
    const char *field_pipe;      /* borrowed from the sizing */
    const char *chain_pipe;      /* borrowed from the sizing */
    double chain_od, block_od;   /* chain pipe body and block OD for the bend [m] */
    double chain_buy;            /* chain pipe to buy incl. cuts [m] */
    int nblock;                  /* rigid blocks */
    double block_length, block_mass; /* each [m, kg] */
    int nspring;                 /* inter-block springs (nblock - 1) */
    struct assembly_spring spring; /* each inter-block spring (fitted 0 when nspring 0) */
    double cw_mass;              /* THE counterweight to order [kg] */
    int cw_rig;                  /* 1: the rig model's (through the capstan), 0: Appendix D's */
    double cw_capstan;           /* e^(mu beta) of the transition pipe (1 when not the rig's) */
    double cw_spreadsheet;       /* Appendix D lower force / g [kg]: the spreadsheet's value */
    double reading;              /* what the rig reads at its upper end [N] (rig model, else
                                    the Appendix D upper force) */
    double allowance;            /* wireline allowance [m] */
    double wire_upper_drawn, wire_lower_drawn; /* route lengths as drawn [m] */
    struct rig_parts parts;      /* rope, wires (length = to buy; rope_k at the drawn length),
                                    their in-series springs and the mouth sheave */
    struct assembly_spring upper_spring, lower_spring; /* the wires' in-series springs */
};

/*
 * Build the assembly of candidate cand with chain pipe chain of sizing r.
 * Returns 0, or -1 (a->ok 0) when the indices are out of range or the
 * profile has fewer than 2 stations.
 */
int assembly_build(const struct scale_result *r, size_t cand, size_t chain, struct assembly *a);

/*
 * Fill the geometry and parts fields of li (profile, casing, blocks,
 * counterweight, wires, springs) from a and r; the caller sets the title
 * fields (name, date, source), circulation and the failing checks.
 */
void assembly_layout_input(const struct scale_result *r, const struct assembly *a,
                           struct layout_input *li);

/*
 * Make every pair's wirelines to buy (scale_chain.wire_upper_length,
 * wire_lower_length) those of its assembly: the drawn route plus the
 * allowance, so the sizing's tables name the lengths the bill orders.
 */
void assembly_size_wires(struct scale_result *r);

#endif
