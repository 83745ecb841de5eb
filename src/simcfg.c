/*
 * Placeholder parsers of the `simulation:` and `measurements:` blocks, so
 * that designs link before the dynamic-chain module (issue 5) replaces this
 * file: both blocks are rejected as not supported yet.
 */
#include "simcfg.h"

#include <stddef.h>

int simcfg_parse(struct yamldoc *doc, yaml_node_t *node, struct sim_config **out,
                 struct diag *d)
{
    *out = NULL;
    return yamldoc_error(doc, node, d, "the simulation block is not supported yet");
}

void simcfg_free(struct sim_config *s)
{
    (void)s;
}

int meascfg_parse(struct yamldoc *doc, yaml_node_t *node, struct meas_config **out,
                  struct diag *d)
{
    *out = NULL;
    return yamldoc_error(doc, node, d, "the measurements block is not supported yet");
}

void meascfg_free(struct meas_config *m)
{
    (void)m;
}
