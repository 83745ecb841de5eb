/* The `measurements:` block of a design: rig logs and fit settings (see meascfg.h). */
#include "meascfg.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Largest iteration limit accepted. */
#define MEASCFG_MAX_ITER 100000L

struct mctx {
    struct meas_config *m;
    struct fit_bound *b; /* the bound being read */
    enum unit_kind unit; /* its unit */
    const char *what;
};

/* ---- logs ---- */

/* Append one log file named by node. */
static int add_log(struct yamldoc *y, yaml_node_t *node, struct meas_config *m, struct diag *d)
{
    char rel[4096];
    struct meas_log *l;

    if (yamldoc_string(y, node, "log", rel, sizeof rel, d) < 0)
        return -1;
    if (rel[0] == '\0')
        return yamldoc_error(y, node, d, "a log file name must not be empty");
    if (m->nlogs == MEASCFG_MAX_LOGS)
        return yamldoc_error(y, node, d, "at most %d logs", MEASCFG_MAX_LOGS);
    l = &m->logs[m->nlogs];
    if (simcfg_relative_path(y->file, rel, l->path, sizeof l->path) < 0)
        return yamldoc_error(y, node, d, "log path too long");
    l->line = (int)node->start_mark.line + 1;
    l->col = (int)node->start_mark.column + 1;
    m->nlogs++;
    return 0;
}

static int log_item(struct yamldoc *y, yaml_node_t *item, int i, void *c, struct diag *d)
{
    (void)i;
    return add_log(y, item, ((struct mctx *)c)->m, d);
}

static int h_logs(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    struct meas_config *m = ((struct mctx *)c)->m;

    if (v->type == YAML_SCALAR_NODE)
        return add_log(y, v, m, d);
    if (v->type != YAML_SEQUENCE_NODE)
        return yamldoc_error(y, v, d, "logs must be a file name or a list of them, got a %s",
                             yamldoc_type_name(v->type));
    if (yamldoc_seq_len(v) == 0)
        return yamldoc_error(y, v, d, "logs must name at least one file");
    return yamldoc_walk_seq(y, v, "logs", log_item, c, d);
}

static int h_loads(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    static const char *const names[] = {"both", "top", "bottom", NULL};
    struct meas_config *m = ((struct mctx *)c)->m;
    int i;

    if (yamldoc_enum(y, v, "loads", names, &i, d) < 0)
        return -1;
    m->fit.use_top = i != 2;
    m->fit.use_bottom = i != 1;
    return 0;
}

/* ---- fit parameters ---- */

static int h_initial(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    struct mctx *x = c;
    return yamldoc_quantity_range(y, v, "initial", x->unit, 0, HUGE_VAL, 0, &x->b->initial, d);
}

static int h_min(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    struct mctx *x = c;
    return yamldoc_quantity_range(y, v, "min", x->unit, 0, HUGE_VAL, 0, &x->b->min, d);
}

static int h_max(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    struct mctx *x = c;
    return yamldoc_quantity_range(y, v, "max", x->unit, 0, HUGE_VAL, 1, &x->b->max, d);
}

static const struct yamldoc_key bound_keys[] = {
    YAMLDOC_KEY("initial", YAML_SCALAR_NODE, h_initial, 0),
    YAMLDOC_KEY("min", YAML_SCALAR_NODE, h_min, 0),
    YAMLDOC_KEY("max", YAML_SCALAR_NODE, h_max, 0),
    YAMLDOC_END,
};

/* A parameter given as a mapping {initial, min, max}, or (optional ones) true/false. */
static int read_bound(struct yamldoc *y, yaml_node_t *v, struct mctx *x, enum fit_kind k,
                      enum unit_kind unit, int optional, struct diag *d)
{
    struct fit_bound *b = &x->m->fit.bound[k];

    x->b = b;
    x->unit = unit;
    if (v->type == YAML_SCALAR_NODE && optional)
        return yamldoc_bool(y, v, fit_kind_name(k), &b->enabled, d);
    if (v->type != YAML_MAPPING_NODE)
        return yamldoc_error(y, v, d, "%s must be %s, got a %s", fit_kind_name(k),
                             optional ? "true, false or a mapping {initial, min, max}"
                                      : "a mapping {initial, min, max}",
                             yamldoc_type_name(v->type));
    b->enabled = 1;
    if (yamldoc_walk_map(y, v, fit_kind_name(k), bound_keys, x, d) < 0)
        return -1;
    if (!isnan(b->min) && !isnan(b->max) && !(b->max > b->min))
        return yamldoc_error(y, v, d, "%s: max must be above min, got %g and %g", fit_kind_name(k),
                             b->max, b->min);
    if (!isnan(b->initial) &&
        ((!isnan(b->min) && b->initial < b->min) || (!isnan(b->max) && b->initial > b->max)))
        return yamldoc_error(y, v, d, "%s: initial value %g is outside [min, max]",
                             fit_kind_name(k), b->initial);
    return 0;
}

static int h_friction(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    return read_bound(y, v, c, FIT_FRICTION, UNIT_NONE, 0, d);
}

static int h_damping(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    return read_bound(y, v, c, FIT_DAMPING, UNIT_DAMPING, 0, d);
}

static int h_block_friction(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    return read_bound(y, v, c, FIT_BLOCK_FRICTION, UNIT_NONE, 1, d);
}

static int h_stochastic(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    return read_bound(y, v, c, FIT_STOCHASTIC, UNIT_NONE, 1, d);
}

static int h_sheave(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    return read_bound(y, v, c, FIT_SHEAVE, UNIT_NONE, 1, d);
}

static const struct yamldoc_key fit_keys[] = {
    YAMLDOC_KEY("friction", YAML_MAPPING_NODE, h_friction, 0),
    YAMLDOC_KEY("damping", YAML_MAPPING_NODE, h_damping, 0),
    YAMLDOC_KEY("block_friction", YAML_NO_NODE, h_block_friction, 0),
    YAMLDOC_KEY("stochastic_amplitude", YAML_NO_NODE, h_stochastic, 0),
    YAMLDOC_KEY("sheave_friction", YAML_NO_NODE, h_sheave, 0),
    YAMLDOC_QTY("sheave_wrap", "sheave_wrap", UNIT_ANGLE, 0, 2 * FIT_DEFAULT_SHEAVE_WRAP, 0,
                struct meas_config, fit.sheave_wrap),
    YAMLDOC_INT_KEY("max_iterations", "max_iterations", 1, MEASCFG_MAX_ITER, struct meas_config,
                    fit.max_iter),
    YAMLDOC_QTY("step_tolerance", "step_tolerance", UNIT_NONE, 0, 1, YAMLDOC_OPEN_LO,
                struct meas_config, fit.xtol),
    YAMLDOC_QTY("difference_step", "difference_step", UNIT_NONE, 0, 1, YAMLDOC_OPEN_LO,
                struct meas_config, fit.fd_step),
    YAMLDOC_END,
};

static int h_fit(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    ((struct mctx *)c)->m->fit_given = 1;
    return yamldoc_walk_obj(y, v, "fit", fit_keys, c, ((struct mctx *)c)->m, d);
}

/* ---- steady window ---- */

static const struct yamldoc_key steady_keys[] = {
    YAMLDOC_QTY("from", "from", UNIT_TIME, -HUGE_VAL, HUGE_VAL, YAMLDOC_REQUIRED,
                struct meas_config, steady_from),
    YAMLDOC_QTY("to", "to", UNIT_TIME, -HUGE_VAL, HUGE_VAL, YAMLDOC_REQUIRED, struct meas_config,
                steady_to),
    YAMLDOC_END,
};

static int h_steady(struct yamldoc *y, yaml_node_t *v, void *c, struct diag *d)
{
    struct meas_config *m = ((struct mctx *)c)->m;

    if (yamldoc_walk_obj(y, v, "steady", steady_keys, c, ((struct mctx *)c)->m, d) < 0)
        return -1;
    if (!(m->steady_to > m->steady_from))
        return yamldoc_error(y, v, d, "steady: to must be after from, got %g s and %g s",
                             m->steady_from, m->steady_to);
    return 0;
}

static const struct yamldoc_key meas_keys[] = {
    YAMLDOC_KEY("logs", YAML_NO_NODE, h_logs, YAMLDOC_REQUIRED),
    YAMLDOC_KEY("loads", YAML_SCALAR_NODE, h_loads, 0),
    YAMLDOC_KEY("fit", YAML_MAPPING_NODE, h_fit, 0),
    YAMLDOC_KEY("steady", YAML_MAPPING_NODE, h_steady, 0),
    YAMLDOC_END,
};

int meascfg_parse(struct yamldoc *doc, yaml_node_t *node, struct meas_config **out, struct diag *d)
{
    struct meas_config *m = calloc(1, sizeof *m);
    struct mctx x;

    *out = NULL;
    if (m == NULL)
        return diag_set(d, EXIT_SYSTEM, NULL, 0, 0, "out of memory");
    m->logs = calloc(MEASCFG_MAX_LOGS, sizeof *m->logs);
    if (m->logs == NULL) {
        free(m);
        return diag_set(d, EXIT_SYSTEM, NULL, 0, 0, "out of memory");
    }
    fit_options_default(&m->fit);
    m->steady_from = m->steady_to = NAN;
    m->line = (int)node->start_mark.line + 1;
    memset(&x, 0, sizeof x);
    x.m = m;
    if (yamldoc_expect(doc, node, YAML_MAPPING_NODE, "measurements", d) < 0 ||
        yamldoc_walk_map(doc, node, "measurements", meas_keys, &x, d) < 0) {
        meascfg_free(m);
        return -1;
    }
    *out = m;
    return 0;
}

void meascfg_free(struct meas_config *m)
{
    if (m == NULL)
        return;
    free(m->logs);
    free(m);
}
