/* Chains built from a design: the field string per joint, or the sized lab chain. */
#include "chainbuild.h"

#include <math.h>
#include <stddef.h>

#include "design.h"
#include "simcfg.h"

int chainbuild_from_design(const struct design *des, const struct sim_config *sim, int field,
                           double joint, struct chain **out, struct diag *d)
{
    (void)sim;
    (void)joint;
    *out = NULL;
    if (des == NULL)
        return diag_set(d, EXIT_BAD_INPUT, NULL, 0, 0,
                        "a %s chain needs a full design (survey, section, field)",
                        field || sim->source == SIM_CHAIN_FIELD ? "field" : "lab");
    return diag_set(d, EXIT_BAD_INPUT, des->path, 0, 0, "this chain is not supported yet");
}
