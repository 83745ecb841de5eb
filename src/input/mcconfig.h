/*
 * The design's key report.monte_carlo as plain data: the keys to sample,
 * their distributions (mc.h) and where each was written.  The design
 * loader fills it; the study (mcstudy.h) runs it.
 */
#ifndef BENDRIG_MCCONFIG_H
#define BENDRIG_MCCONFIG_H

#include <stddef.h>

#include <yaml.h>

#include "diag.h"
#include "mc.h"

struct yamldoc;

/* Most keys one study varies (sweep's limit too). */
#define MCCONFIG_MAX_KEYS 16
/* Longest key (dotted path) and value text, with the NUL (sweep's limits too). */
#define MCCONFIG_KEY_MAX 128
#define MCCONFIG_VALUE_MAX 96

/* report.monte_carlo.samples: default and bounds. */
#define MCSTUDY_DEFAULT_SAMPLES 200
#define MCSTUDY_MIN_SAMPLES 2
#define MCSTUDY_MAX_SAMPLES 10000
/* report.monte_carlo.seed when absent (as sweep --seed). */
#define MCSTUDY_DEFAULT_SEED 1
/* Longest "FILE:LINE:COL" of a key, with the NUL. */
#define MCSTUDY_WHERE_MAX 4200

/* The key report.monte_carlo of a design. */
struct mcstudy_config {
    int samples, seed;
    size_t nkeys;
    char key[MCCONFIG_MAX_KEYS][MCCONFIG_KEY_MAX];   /* dotted design keys (field.friction) */
    char text[MCCONFIG_MAX_KEYS][MCCONFIG_VALUE_MAX]; /* the distributions as written */
    char where[MCCONFIG_MAX_KEYS][MCSTUDY_WHERE_MAX]; /* each distribution's place (messages) */
    struct mc_dist dist[MCCONFIG_MAX_KEYS];
    char samples_where[MCSTUDY_WHERE_MAX]; /* report.monte_carlo.samples, else the block */
    size_t doc_len;
    char doc[];     /* the design's source text (doc_len bytes and a NUL), every sample's base */
};

/*
 * Parse the mapping node of report.monte_carlo of y: samples, seed and
 * sample (a mapping of design keys, dotted or nested, to distributions as
 * `--sample` takes them: normal(MEAN, SD) or uniform(A, B), a unit may
 * follow) into a new *out (free with mcstudy_config_free).  0, or -1 with
 * d set (located at the key).
 */
int mcstudy_parse(struct yamldoc *y, yaml_node_t *node, struct mcstudy_config **out,
                  struct diag *d);
/* Free a config; NULL is a no-op. */
void mcstudy_config_free(struct mcstudy_config *c);

#endif
