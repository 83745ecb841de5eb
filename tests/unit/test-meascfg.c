/*
 * Unit tests of meascfg, the `measurements:` block (issue 11): log paths
 * relative to the design, the loads, the fit bounds in SI (hand
 * conversions in the comments), defaults, and located errors.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "blocktest.h"
#include "meascfg.h"
#include "testlib.h"

#define PI 3.14159265358979323846

/* The block parser for block_parse(). */
static int parse_fn(struct yamldoc *y, yaml_node_t *node, void *out, struct diag *d)
{
    return meascfg_parse(y, node, out, d);
}

/* Parse the measurements block of text into *m (NULL on error, the message in *d). */
static int parse(const char *text, struct meas_config **m, struct diag *d)
{
    *m = NULL;
    return block_parse(text, "measurements", parse_fn, m, d);
}

/* text is refused at line:col with a message starting with want. */
static void refused(const char *text, int line, int col, const char *want, const char *what)
{
    struct meas_config *m;
    struct diag d;
    int rc = parse(text, &m, &d);

    block_refused(rc, m == NULL, &d, line, col, want, what);
    meascfg_free(m);
}

int main(void)
{
    struct meas_config *m;
    struct fit_bound *b;
    struct diag d;

    test_ok(parse("measurements:\n"
                  "  logs: [a.csv, /abs/b.csv]\n"
                  "  loads: top\n"
                  "  fit:\n"
                  "    friction: { initial: 0.2, min: 0.05, max: 0.8 }\n"
                  "    damping: { initial: 0.5 kN*s/m, max: 1 kN*s/m }\n"
                  "    block_friction: true\n"
                  "    sheave_wrap: 90 deg\n"
                  "    max_iterations: 40\n"
                  "  steady: { from: 6 s, to: 0.15 min }\n",
                  &m, &d) == 0 &&
                m != NULL,
            "a full measurements block parses");
    if (m == NULL) {
        printf("#   %d:%d: %s\n", d.line, d.col, d.msg);
        return test_done();
    }
    test_ok(m->nlogs == 2, "two logs");
    test_str(m->logs[0].path, "dir/a.csv", "a.csv is relative to the design's folder");
    test_str(m->logs[1].path, "/abs/b.csv", "an absolute log is kept");
    test_ok(m->logs[0].line == 2 && m->logs[0].col == 10 && m->logs[1].col == 17,
            "each log remembers where the design names it (2:10, 2:17)");
    test_ok(m->fit.use_top && !m->fit.use_bottom, "loads: top");
    b = &m->fit.bound[FIT_FRICTION];
    test_ok(b->enabled && b->initial == 0.2 && b->min == 0.05 && b->max == 0.8,
            "friction {0.2, 0.05, 0.8}");
    b = &m->fit.bound[FIT_DAMPING];
    test_ok(b->enabled && b->initial == 500 && b->max == 1000 && isnan(b->min),
            "damping {0.5 kN*s/m, max 1 kN*s/m} = {500, 1000} N*s/m, min automatic");
    test_ok(m->fit.bound[FIT_BLOCK_FRICTION].enabled, "block_friction: true");
    test_ok(!m->fit.bound[FIT_STOCHASTIC].enabled && !m->fit.bound[FIT_SHEAVE].enabled,
            "stochastic and sheave off by default");
    test_rel(m->fit.sheave_wrap, PI / 2, 1e-12, "sheave_wrap 90 deg = pi/2");
    test_ok(m->fit.max_iter == 40, "max_iterations 40");
    test_abs(m->steady_from, 6, 0, "steady from 6 s");
    test_abs(m->steady_to, 9, 1e-12, "steady to 0.15 min = 9 s");
    test_ok(m->fit_given && m->line == 2, "fit given; block on line 2");
    meascfg_free(m);

    /* Defaults. */
    test_ok(parse("measurements:\n  logs: log.csv\n", &m, &d) == 0 && m != NULL, "logs only");
    if (m != NULL) {
        test_ok(m->nlogs == 1 && strcmp(m->logs[0].path, "dir/log.csv") == 0,
                "one log as a scalar");
        test_ok(m->fit.use_top && m->fit.use_bottom, "loads default both");
        test_ok(m->fit.bound[FIT_FRICTION].enabled && m->fit.bound[FIT_DAMPING].enabled &&
                    isnan(m->fit.bound[FIT_FRICTION].initial),
                "friction and damping fitted by default, initial values automatic");
        test_ok(isnan(m->steady_from) && isnan(m->steady_to), "steady window automatic");
        test_ok(m->fit.max_iter == FIT_DEFAULT_MAX_ITER && !m->fit_given, "default iterations");
        test_rel(m->fit.sheave_wrap, PI, 1e-12, "sheave_wrap defaults to 180 deg");
    }
    meascfg_free(m);
    test_ok(parse("measurements:\n  logs: l.csv\n  fit:\n    damping: { initial: 10 lbf*s/in }\n",
                  &m, &d) == 0 &&
                m != NULL,
            "damping in lbf*s/in");
    /* 10 lbf*s/in = 10 x 4.4482216152605 N / 0.0254 m = 1751.268352 N*s/m */
    if (m != NULL)
        test_rel(m->fit.bound[FIT_DAMPING].initial, 1751.268352, 1e-8,
                 "10 lbf*s/in = 1751.268 N*s/m");
    meascfg_free(m);

    /* Errors, located. */
    refused("measurements:\n  loads: top\n", 2, 3, "missing key 'logs' in measurements",
            "logs is required");
    refused("measurements:\n  logs: []\n", 2, 9, "logs must name at least one file", "empty logs");
    refused("measurements:\n  logs: ''\n", 2, 9, "a log file name must not be empty", "empty name");
    refused("measurements:\n  logs: a.csv\n  loads: middle\n", 3, 10, "unknown loads 'middle'",
            "unknown loads");
    refused("measurements:\n  logs: a.csv\n  fit:\n    friction: { min: 0.5, max: 0.2 }\n", 4, 15,
            "friction: max must be above min, got 0.2 and 0.5", "max below min");
    refused("measurements:\n  logs: a.csv\n  fit:\n    friction: { initial: 0.9, max: 0.8 }\n", 4,
            15, "friction: initial value 0.9 is outside [min, max]", "initial above max");
    refused("measurements:\n  logs: a.csv\n  fit:\n    max_iterations: 0x10\n", 4, 21,
            "max_iterations must be a whole number, got '0x10'", "max_iterations in hex");
    refused("measurements:\n  logs: a.csv\n  fit:\n    sheave_wrap: 400 deg\n", 4, 18,
            "sheave_wrap must be between 0 and 360 deg", "sheave_wrap above 360 deg");
    refused("measurements:\n  logs: a.csv\n  steady: { from: 8 s, to: 6 s }\n", 3, 11,
            "steady: to must be after from, got 8 s and 6 s", "steady window backwards");
    refused("measurements:\n  logs: a.csv\n  fit:\n    damping: 300\n", 4, 14,
            "damping must be a mapping", "damping not a mapping");
    meascfg_free(NULL);
    test_ok(1, "meascfg_free(NULL) is a no-op");
    return test_done();
}
