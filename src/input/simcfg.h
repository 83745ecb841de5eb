/*
 * The `simulation:` and `measurements:` blocks of a design file.  The design
 * loader (design.c) hands each block's node to these parsers and keeps the
 * results in struct design (design->sim, design->meas); the structs are
 * defined by the dynamic-chain module (simcfg.c), so the design
 * loader never looks inside them.
 */
#ifndef BENDRIG_SIMCFG_H
#define BENDRIG_SIMCFG_H

#include <yaml.h>

#include "diag.h"
#include "yamldoc.h"

struct sim_config;  /* the `simulation:` block: chain, friction law, block motion, run */
struct meas_config; /* the `measurements:` block: rig logs for calibration */

/*
 * Parse the value node of the top-level key `simulation` (a mapping) into a
 * new struct in *out (caller frees with simcfg_free).  Errors are located
 * via yamldoc_error(); returns 0, or -1 with d set and *out NULL.  doc->file
 * is the design's path (relative files in the block are relative to it).
 */
int simcfg_parse(struct yamldoc *doc, yaml_node_t *node, struct sim_config **out,
                 struct diag *d);
/* Free a sim_config; NULL is a no-op. */
void simcfg_free(struct sim_config *s);

/* As simcfg_parse(), for the top-level key `measurements`. */
int meascfg_parse(struct yamldoc *doc, yaml_node_t *node, struct meas_config **out,
                  struct diag *d);
/* Free a meas_config; NULL is a no-op. */
void meascfg_free(struct meas_config *m);

/* ---- The `simulation:` block (defined by the dynamic-chain module) ---- */

#include <stddef.h>

#include "chaindef.h"

/* Joint length of a field-string chain when neither the design nor --joint gives one (m). */
#define SIMCFG_DEFAULT_JOINT 9.1
/*
 * What a chain block and a travelling block can be (bendrig-design(5)):
 * a block of 1 g to 1000 t, the block accelerating at most 100 m/s^2
 * (about 10 g) and starting at most 10 m/s either way.  Beyond them the
 * input is a unit slip, and the integrator would fail or run for ever.
 */
#define SIMCFG_MIN_MASS 1e-3
#define SIMCFG_MAX_MASS 1e6
#define SIMCFG_MAX_ACCEL 100.0
#define SIMCFG_MAX_VELOCITY 10.0

/* Where a simulation's chain comes from (`simulation: chain:`). */
enum sim_chain_source {
    SIM_CHAIN_LIST,  /* an explicit list of blocks and springs (the thesis's Table 6) */
    SIM_CHAIN_LAB,   /* `chain: lab`: the lab chain sized from the design */
    SIM_CHAIN_FIELD, /* `chain: field`: the field string, one block per joint */
};

struct sim_config {
    enum sim_chain_source source;
    size_t nblocks;             /* SIM_CHAIN_LIST: the blocks, deepest first */
    struct chain_block *blocks; /* owned; damping and mu NAN where the item gave none */
    double *damping;            /* owned: `damping:` as a list, ndamping entries */
    size_t ndamping;
    double damping_all;         /* N*s/m, `damping:` as one number; NAN when absent */
    double joint_length;        /* m, field chains (`joint_length:`) */
    int buoyancy_given;         /* buoyancy_factor given (else the design's, or 1) */
    int gravity_given;          /* gravity given (else the design's, or 9.81) */
    int mu_given;               /* friction mu given (else the design's, per depth) */
    int block_given;            /* `block:` given; else (lab and field chains) the job sets
                                   the design's trip under its law (verify_trip) */
    /* Every other setting: friction, buoyancy, gravity, block position (samples owned
       here), motion, output, tolerances, stepper.  run.n is 0 and run.block NULL. */
    struct chain run;
    char bpos_file[4096]; /* measured block position file, "" = the generated profile */
    int line;             /* source line of the block, for messages */
};

/*
 * A new chain of the n given blocks (deepest first) with s's settings: the
 * damping list (which must have n entries) or number fills each block's
 * damping where the block gave none.  Returns NULL with d set.  Caller frees.
 */
struct chain *simcfg_chain(const struct sim_config *s, const struct chain_block *blocks,
                           size_t n, struct diag *d);

/*
 * A file name rel given in the design at base, resolved relative to the
 * design's directory into buf (an absolute rel, or a base without a
 * directory, is kept as it is).  Returns 0, or -1 when it does not fit.
 */
int simcfg_relative_path(const char *base, const char *rel, char *buf, size_t size);

#endif
