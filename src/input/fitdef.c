/* The fit's options: their defaults and the names of the kinds (see fitdef.h). */
#include "fitdef.h"

#include <math.h>
#include <string.h>

static const char *const kind_names[FIT_KIND_COUNT] = {
    "friction", "damping", "block_friction", "stochastic_amplitude", "sheave_friction",
};

const char *fit_kind_name(enum fit_kind k)
{
    return (unsigned)k < FIT_KIND_COUNT ? kind_names[k] : "?";
}

void fit_options_default(struct fit_options *o)
{
    int k;

    memset(o, 0, sizeof *o);
    for (k = 0; k < FIT_KIND_COUNT; k++) {
        o->bound[k].enabled = k == FIT_FRICTION || k == FIT_DAMPING;
        o->bound[k].initial = o->bound[k].min = o->bound[k].max = NAN;
    }
    o->sheave_wrap = FIT_DEFAULT_SHEAVE_WRAP;
    o->use_top = o->use_bottom = 1;
    o->max_iter = FIT_DEFAULT_MAX_ITER;
    o->xtol = FIT_DEFAULT_XTOL;
    o->gtol = FIT_DEFAULT_GTOL;
    o->fd_step = FIT_DEFAULT_FD_STEP;
}
