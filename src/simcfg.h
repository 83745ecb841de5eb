/*
 * The `simulation:` and `measurements:` blocks of a design file.  The design
 * loader (design.c) hands each block's node to these parsers and keeps the
 * results in struct design (design->sim, design->meas); the structs are
 * defined by the dynamic-chain module (simcfg.c, issue 5), so the design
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

#endif
