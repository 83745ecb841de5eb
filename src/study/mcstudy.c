/* The design's Monte Carlo study: its key, its run through sweep, its summaries (see mcstudy.h). */
#include "mcstudy.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "out.h"
#include "simcost.h"
#include "yamldoc.h"

/* ---- the key report.monte_carlo ---- */

/* Where node is, for messages: "FILE:LINE:COL", or the --set option that made it. */
static void where(struct yamldoc *y, const yaml_node_t *node, char *buf, size_t n)
{
    struct diag t;

    diag_clear(&t);
    yamldoc_error(y, node, &t, "here");
    if (t.line > 0)
        snprintf(buf, n, "%.4000s:%d:%d", t.file, t.line, t.col);
    else
        snprintf(buf, n, "%.4000s", t.file);
}

/* Add key (dotted) = the distribution text at node v to c; 0, or -1 with d set at v. */
static int add_sample(struct yamldoc *y, yaml_node_t *v, const char *key,
                      struct mcstudy_config *c, struct diag *d)
{
    char arg[SWEEP_KEY_MAX + SWEEP_VALUE_MAX + 2], k[SWEEP_KEY_MAX];
    const char *text = yamldoc_text(v);
    struct diag e;
    size_t i;

    if (text == NULL || strlen(text) >= SWEEP_VALUE_MAX)
        return yamldoc_error(y, v, d, "report.monte_carlo.sample.%s: expected normal(MEAN, SD) "
                                      "or uniform(A, B)%s",
                             key, text != NULL ? ", got a longer text" : "");
    for (i = 0; i < c->nkeys; i++)
        if (strcmp(c->key[i], key) == 0)
            return yamldoc_error(y, v, d, "%s is sampled twice (first at %s)", key, c->where[i]);
    if (c->nkeys == SWEEP_MAX_KEYS)
        return yamldoc_error(y, v, d, "at most %d keys may be sampled", SWEEP_MAX_KEYS);
    snprintf(arg, sizeof arg, "%s=%s", key, text);
    diag_clear(&e);
    if (mc_parse(arg, k, sizeof k, &c->dist[c->nkeys], &e) < 0)
        return yamldoc_error(y, v, d, "%s", e.msg);
    snprintf(c->key[c->nkeys], SWEEP_KEY_MAX, "%s", key);
    snprintf(c->text[c->nkeys], SWEEP_VALUE_MAX, "%s", text);
    where(y, v, c->where[c->nkeys], MCSTUDY_WHERE_MAX);
    c->nkeys++;
    return 0;
}

/* The keys under map, prefix.KEY (a nested mapping continues the dotted key); 0 or -1. */
static int sample_keys(struct yamldoc *y, yaml_node_t *map, const char *prefix,
                       struct mcstudy_config *c, struct diag *d)
{
    yaml_node_pair_t *pr;

    if (yamldoc_expect(y, map, YAML_MAPPING_NODE, "report.monte_carlo.sample", d) < 0)
        return -1;
    for (pr = map->data.mapping.pairs.start; pr < map->data.mapping.pairs.top; pr++) {
        yaml_node_t *k = yaml_document_get_node(&y->doc, pr->key);
        yaml_node_t *v = yaml_document_get_node(&y->doc, pr->value);
        const char *name = yamldoc_text(k);
        char key[SWEEP_KEY_MAX];

        if (name == NULL || name[0] == '\0' || v == NULL)
            return yamldoc_error(y, k, d, "report.monte_carlo.sample: expected KEY: DISTRIBUTION");
        if ((size_t)snprintf(key, sizeof key, "%s%s%s", prefix, prefix[0] ? "." : "", name) >=
            sizeof key)
            return yamldoc_error(y, k, d, "the key is longer than %d bytes", SWEEP_KEY_MAX - 1);
        if (v->type == YAML_MAPPING_NODE ? sample_keys(y, v, key, c, d) < 0
                                         : add_sample(y, v, key, c, d) < 0)
            return -1;
    }
    if (c->nkeys == 0)
        return yamldoc_error(y, map, d, "report.monte_carlo.sample names no key to sample");
    return 0;
}

static int h_sample(struct yamldoc *y, yaml_node_t *v, void *ctx, struct diag *d)
{
    return sample_keys(y, v, "", ctx, d);
}

/* samples: a whole number, remembered with where it is (the cost message points at it). */
static int h_samples(struct yamldoc *y, yaml_node_t *v, void *ctx, struct diag *d)
{
    struct mcstudy_config *c = ctx;
    long n;

    if (yamldoc_int(y, v, "report.monte_carlo.samples", MCSTUDY_MIN_SAMPLES, MCSTUDY_MAX_SAMPLES,
                    &n, d) < 0)
        return -1;
    c->samples = (int)n;
    where(y, v, c->samples_where, sizeof c->samples_where);
    return 0;
}

static const struct yamldoc_key mc_keys[] = {
    YAMLDOC_KEY("samples", YAML_SCALAR_NODE, h_samples, 0),
    YAMLDOC_INT_KEY("seed", "report.monte_carlo.seed", 0, 2147483647, struct mcstudy_config, seed),
    YAMLDOC_KEY("sample", YAML_MAPPING_NODE, h_sample, YAMLDOC_REQUIRED),
    YAMLDOC_END,
};

int mcstudy_parse(struct yamldoc *y, yaml_node_t *node, struct mcstudy_config **out,
                  struct diag *d)
{
    struct mcstudy_config *c = calloc(1, sizeof *c + y->len + 1);

    mcstudy_config_free(*out);
    *out = NULL;
    if (c == NULL)
        return diag_set(d, EXIT_SYSTEM, y->file, 0, 0, "out of memory");
    memcpy(c->doc, y->text, y->len + 1);
    c->doc_len = y->len;
    c->samples = MCSTUDY_DEFAULT_SAMPLES;
    c->seed = MCSTUDY_DEFAULT_SEED;
    where(y, node, c->samples_where, sizeof c->samples_where);
    if (yamldoc_walk_obj(y, node, "report.monte_carlo", mc_keys, c, c, d) < 0) {
        mcstudy_config_free(c);
        return -1;
    }
    *out = c;
    return 0;
}

void mcstudy_config_free(struct mcstudy_config *c)
{
    free(c); /* the document is part of it */
}

/* ---- the run ---- */

void mcstudy_free(struct mcstudy *m)
{
    int l;

    if (m == NULL)
        return;
    free(m->draw);
    free(m->ran);
    free(m->pass);
    free(m->upper);
    for (l = 0; l < SCALE_LAW_COUNT; l++) {
        free(m->peak[l]);
        free(m->rms[l]);
    }
    free(m);
}

/* A study of n samples of nkeys keys, arrays NAN; NULL when out of memory. */
static struct mcstudy *study_alloc(size_t n, size_t nkeys)
{
    struct mcstudy *m = calloc(1, sizeof *m);
    size_t i;
    int l, ok;

    if (m == NULL)
        return NULL;
    m->n = n;
    m->nkeys = nkeys;
    m->draw = malloc(n * nkeys * sizeof *m->draw);
    m->ran = calloc(n, sizeof *m->ran);
    m->pass = calloc(n, sizeof *m->pass);
    m->upper = malloc(n * sizeof *m->upper);
    ok = m->draw && m->ran && m->pass && m->upper;
    for (l = 0; l < SCALE_LAW_COUNT; l++) {
        m->peak[l] = malloc(n * sizeof *m->peak[l]);
        m->rms[l] = malloc(n * sizeof *m->rms[l]);
        ok = ok && m->peak[l] && m->rms[l];
    }
    if (!ok) {
        mcstudy_free(m);
        return NULL;
    }
    for (i = 0; i < n; i++) {
        m->upper[i] = NAN;
        for (l = 0; l < SCALE_LAW_COUNT; l++)
            m->peak[l][i] = m->rms[l][i] = NAN;
    }
    return m;
}

/* Take the sweep's cases and results into m. */
static void take(struct mcstudy *m, const struct sweep *s, const struct sweep_result *res)
{
    size_t i, k;
    int f;

    for (i = 0; i < m->n; i++) {
        const struct sweep_result *r = &res[i];

        for (k = 0; k < m->nkeys; k++)
            m->draw[i * m->nkeys + k] = s->num[i * s->nkeys + k];
        if (r->status != EXIT_OK) {
            if (m->first_error_case == 0) {
                m->first_error_case = i + 1;
                snprintf(m->first_error, sizeof m->first_error, "%s", r->message);
            }
            continue;
        }
        m->ran[i] = 1;
        m->nran++;
        m->pass[i] = r->recommended; /* the held pair passes every check */
        m->npass += r->recommended != 0;
        m->upper[i] = r->upper;
        for (f = 0; f < r->nlaws; f++) {
            int law = r->fidelity[f].law;
            m->peak[law][i] = r->fidelity[f].peak;
            m->rms[law][i] = r->fidelity[f].rms;
            m->laws |= 1u << law;
        }
    }
}

/* Summarize x[0..n) into *s (x kept: summarized from a copy in tmp). */
static void summarize(const double *x, size_t n, double *tmp, struct mc_summary *s)
{
    memcpy(tmp, x, n * sizeof *tmp);
    mc_summarize(tmp, n, s);
}

/* The summaries and the histograms of m (tmp: room for n doubles). */
static void summaries(struct mcstudy *m, double *tmp)
{
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    size_t i, k, npeak = 0;
    int l;

    for (k = 0; k < m->nkeys; k++) {
        for (i = 0; i < m->n; i++)
            tmp[i] = m->draw[i * m->nkeys + k];
        mc_summarize(tmp, m->n, &m->key_sum[k]);
    }
    summarize(m->upper, m->n, tmp, &m->upper_sum);
    mc_hist_bins(&m->upper_hist, m->upper_sum.min, m->upper_sum.max, m->upper_sum.n);
    mc_hist_fill(&m->upper_hist, m->upper, m->n);
    for (l = 0; l < SCALE_LAW_COUNT; l++) {
        summarize(m->peak[l], m->n, tmp, &m->peak_sum[l]);
        summarize(m->rms[l], m->n, tmp, &m->rms_sum[l]);
        if (m->peak_sum[l].n > 0) {
            lo = fmin(lo, m->peak_sum[l].min);
            hi = fmax(hi, m->peak_sum[l].max);
            npeak = m->peak_sum[l].n > npeak ? m->peak_sum[l].n : npeak;
        }
    }
    for (l = 0; l < SCALE_LAW_COUNT; l++) { /* one set of bins for every law */
        mc_hist_bins(&m->peak_hist[l], lo, hi, npeak);
        mc_hist_fill(&m->peak_hist[l], m->peak[l], m->n);
    }
}

/* Refuse a study that would cost more than the budget; 0, or -1 with d set. */
static int check_cost(const struct mcstudy_config *c, const struct mcstudy_opts *o, double *work,
                      struct diag *d)
{
    double budget = o->budget > 0 ? o->budget : SIMCOST_DEFAULT_BUDGET;

    *work = (double)c->samples * o->work;
    if (!(*work > budget))
        return 0;
    return diag_set(d, EXIT_BAD_INPUT, c->samples_where, 0, 0,
                    "report.monte_carlo: %d samples would cost about %.2g block-steps (each "
                    "sample is sized, checked and verified: %.2g block-steps, what the design's "
                    "own verification took), over the budget of %.2g; take fewer samples, or "
                    "raise the budget with --budget N",
                    c->samples, *work, o->work, budget);
}

/* The sweep of c's samples, each with the pair of o (built into s); 0, or -1 with d set. */
static int build(const struct mcstudy_config *c, struct sweep *s, struct diag *d)
{
    size_t k;

    sweep_init(s);
    for (k = 0; k < c->nkeys; k++)
        if (sweep_add_sample(s, c->key[k], c->where[k], &c->dist[k], d) < 0)
            return -1;
    return sweep_expand(s, (size_t)c->samples, (unsigned long)c->seed, d);
}

int mcstudy_run(const struct mcstudy_config *c, const char *path, const struct mcstudy_opts *o,
                struct mcstudy **out, struct diag *d)
{
    struct sweep_run_opts ro = {.model = o->model, .jobs = o->jobs, .verify = 1, .pair = o->pair};
    struct sweep_result *res = NULL;
    struct mcstudy *m = NULL;
    struct yamldoc base;
    struct sweep s;
    double work, *tmp = NULL;
    int rc;

    *out = NULL;
    memset(&base, 0, sizeof base);
    sweep_init(&s);
    if (check_cost(c, o, &work, d) < 0)
        return -1;
    if (ro.jobs <= 0)
        ro.jobs = sweep_default_jobs();
    rc = build(c, &s, d);
    if (rc == 0)
        rc = yamldoc_load_buffer(&base, path, c->doc, c->doc_len, d);
    if (rc == 0)
        rc = sweep_check_samples(&s, &base, path, d);
    if (rc == 0) {
        res = calloc(s.nrun, sizeof *res);
        tmp = malloc(s.nrun * sizeof *tmp);
        m = study_alloc(s.nrun, s.nkeys);
        if (res == NULL || tmp == NULL || m == NULL)
            rc = diag_set(d, EXIT_SYSTEM, NULL, 0, 0, "out of memory");
    }
    if (rc == 0)
        rc = sweep_run(&s, &base, path, &ro, res, d);
    if (rc == 0) {
        take(m, &s, res);
        summaries(m, tmp);
        m->work = work;
        if (m->nran == 0)
            rc = diag_set(d, EXIT_BAD_INPUT, c->where[0], 0, 0,
                          "report.monte_carlo: none of the %zu samples ran (sample %zu: %s)",
                          m->n, m->first_error_case, m->first_error);
    }
    if (rc == 0)
        *out = m;
    else
        mcstudy_free(m);
    free(tmp);
    free(res);
    yamldoc_free(&base);
    sweep_free(&s);
    return rc;
}

/* ---- mc.csv ---- */

int mcstudy_write_csv(FILE *fp, const struct mcstudy_config *c, const struct mcstudy *m)
{
    char name[SCALE_LAW_COUNT * 2][48];
    int nlaw = 0, law, col, rc;
    struct table *t;
    size_t i, k;

    for (law = 0; law < SCALE_LAW_COUNT; law++)
        nlaw += (m->laws >> law) & 1u;
    t = table_alloc(4 + (int)m->nkeys + 2 * nlaw);
    if (t == NULL)
        return -1;
    table_column(t, 0, "sample", NULL, 0);
    for (k = 0; k < m->nkeys; k++)
        table_column(t, 1 + (int)k, c->key[k], c->dist[k].unit, 6);
    col = 1 + (int)m->nkeys;
    table_column(t, col++, "ran", NULL, 0);
    table_column(t, col++, "pass", NULL, 0);
    table_column(t, col++, "lab upper", "N", 3);
    for (law = 0; law < SCALE_LAW_COUNT; law++)
        if ((m->laws >> law) & 1u) {
            snprintf(name[2 * law], sizeof name[0], "%s peak error", scale_law_names[law]);
            snprintf(name[2 * law + 1], sizeof name[0], "%s rms error", scale_law_names[law]);
            table_column(t, col++, name[2 * law], NULL, 6);
            table_column(t, col++, name[2 * law + 1], NULL, 6);
        }
    for (i = 0; i < m->n; i++) {
        table_num(t, (double)(i + 1));
        for (k = 0; k < m->nkeys; k++)
            table_num(t, m->draw[i * m->nkeys + k]);
        table_num(t, m->ran[i]);
        table_num(t, m->ran[i] ? m->pass[i] : NAN);
        table_num(t, m->upper[i]);
        for (law = 0; law < SCALE_LAW_COUNT; law++)
            if ((m->laws >> law) & 1u) {
                table_num(t, m->peak[law][i]);
                table_num(t, m->rms[law][i]);
            }
    }
    rc = table_print(t, fp, OUT_CSV);
    table_free(t);
    return rc;
}
