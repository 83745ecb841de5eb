/*
 * Unit tests of the bend finder (sections.c) on synthetic surveys whose
 * bends are known by construction: stations every 30 m, constant build
 * rates at constant azimuth (so each interval's dogleg is its inclination
 * change, exactly), and a turn at constant inclination.
 */
#include <stdlib.h>

#include "sections.h"
#include "survey.h"
#include "testlib.h"
#include "trajectory.h"

#define DEG ANGLE_RAD_PER_DEG
#define MAXST 512

/* A survey under construction: stations every 30 m from MD 0. */
struct build {
    size_t n;
    double md[MAXST], inc[MAXST], azi[MAXST];
};

/* Append k intervals of 30 m changing inclination by dinc and azimuth by dazi (deg) each. */
static void add(struct build *b, int k, double dinc, double dazi)
{
    int i;

    if (b->n == 0) {
        b->md[0] = 0;
        b->inc[0] = 0;
        b->azi[0] = 90 * DEG;
        b->n = 1;
    }
    for (i = 0; i < k; i++, b->n++) {
        b->md[b->n] = b->md[b->n - 1] + 30;
        b->inc[b->n] = b->inc[b->n - 1] + dinc * DEG;
        b->azi[b->n] = b->azi[b->n - 1] + dazi * DEG;
    }
}

/* The bends of b with hold_max (0 = default). */
static struct sections find(const struct build *b, double hold_max)
{
    struct sections_opts o = {0, hold_max, 10};
    struct sections s = {0};
    struct diag d;
    struct survey *sv = survey_from_arrays(b->n, b->md, b->inc, b->azi, &d);
    struct traj *t = sv != NULL ? traj_compute(sv, NAN, &d) : NULL;

    if (t == NULL || sections_find(t, &o, &s, &d) != 0)
        test_ok(0, "survey, trajectory and bends computed");
    traj_free(t);
    survey_free(sv);
    return s;
}

/* Vertical 900 m, build 2 deg/30 m to 30 deg, hold 600 m, drop 1.5 deg/30 m to 15 deg, hold. */
static void test_build_drop(void)
{
    struct build b = {0};
    struct sections s;

    add(&b, 30, 0, 0);
    add(&b, 15, 2, 0);
    add(&b, 20, 0, 0);
    add(&b, 10, -1.5, 0);
    add(&b, 10, 0, 0);
    s = find(&b, 0);
    if (!test_ok(s.n == 2, "build and drop: two bends"))
        return;
    test_ok(s.s[0].kind == SECTION_BUILD, "the build first (30 deg of dogleg against 15)");
    test_abs(s.s[0].from, 900, 1e-9, "build from MD 900 m");
    test_abs(s.s[0].to, 1350, 1e-9, "build to MD 1350 m");
    test_abs(s.s[0].dogleg / DEG, 30, 1e-9, "build dogleg 30 deg");
    test_abs(s.s[0].inc_to / DEG, 30, 1e-9, "build ends at 30 deg");
    test_abs(s.s[0].dls_max / DEG * 30, 2, 1e-9, "build DLS 2 deg/30m");
    test_abs(s.s[0].factor, 45, 1e-9, "build factor 450 m / 10 m");
    test_ok(s.s[1].kind == SECTION_DROP, "then the drop");
    test_abs(s.s[1].from, 1950, 1e-9, "drop from MD 1950 m");
    test_abs(s.s[1].to, 2250, 1e-9, "drop to MD 2250 m");
    test_abs(s.s[1].inc_to / DEG, 15, 1e-9, "drop ends at 15 deg");
    test_abs(s.s[1].dogleg / DEG, 15, 1e-9, "drop dogleg 15 deg");
    sections_free(&s);
    sections_free(&s);
}

/* A vertical well and a straight slant well have no bend. */
static void test_none(void)
{
    struct build b = {0};
    struct sections s;

    add(&b, 100, 0, 0);
    s = find(&b, 0);
    test_ok(s.n == 0 && s.s == NULL, "vertical well: no bend");
    sections_free(&s);
    /* 0.9 deg/30 m is below the default 1 deg/30 m: a hold */
    b.n = 0;
    add(&b, 10, 0, 0);
    add(&b, 20, 0.9, 0);
    s = find(&b, 0);
    test_ok(s.n == 0, "0.9 deg/30m everywhere: no bend");
    sections_free(&s);
}

/* A 60 m hold inside a build is kept inside it by the default 100 m; 50 m splits it. */
static void test_hold(void)
{
    struct build b = {0};
    struct sections s;

    add(&b, 10, 0, 0);
    add(&b, 10, 2, 0);
    add(&b, 2, 0, 0);
    add(&b, 10, 2, 0);
    add(&b, 10, 0, 0);
    s = find(&b, 0);
    test_ok(s.n == 1 && s.s[0].kind == SECTION_BUILD, "60 m hold inside: one build");
    if (s.n == 1) {
        test_abs(s.s[0].from, 300, 1e-9, "merged build from MD 300 m");
        test_abs(s.s[0].to, 960, 1e-9, "merged build to MD 960 m");
        test_abs(s.s[0].dogleg / DEG, 40, 1e-9, "merged build dogleg 40 deg");
    }
    sections_free(&s);
    s = find(&b, 50);
    test_ok(s.n == 2, "hold_max 50 m: two builds");
    if (s.n == 2)
        test_ok(s.s[0].from + s.s[1].from == 300 + 660 && s.s[0].to + s.s[1].to == 600 + 960,
                "split at the hold: MD 300-600 m and 660-960 m");
    sections_free(&s);
}

/* A reversal of 2 deg inside a build does not split it; one of 6 deg does. */
static void test_reversal(void)
{
    struct build b = {0};
    struct sections s;

    add(&b, 10, 0, 0);
    add(&b, 10, 2, 0);
    add(&b, 1, -2, 0);
    add(&b, 10, 2, 0);
    add(&b, 10, 0, 0);
    s = find(&b, 0);
    test_ok(s.n == 1 && s.s[0].kind == SECTION_BUILD, "2 deg reversal: one build");
    if (s.n == 1)
        test_abs(s.s[0].inc_to / DEG, 38, 1e-9, "build to 38 deg");
    sections_free(&s);

    b.n = 0;
    add(&b, 10, 0, 0);
    add(&b, 10, 2, 0);
    add(&b, 3, -2, 0);
    add(&b, 10, 2, 0);
    add(&b, 10, 0, 0);
    s = find(&b, 0);
    test_ok(s.n == 3, "6 deg reversal: build, drop, build");
    if (s.n == 3) {
        test_ok(s.s[0].kind == SECTION_BUILD && s.s[1].kind == SECTION_BUILD &&
                    s.s[2].kind == SECTION_DROP,
                "the builds (20 deg each) before the drop (6 deg)");
        test_abs(s.s[2].from, 600, 1e-9, "drop from the peak, MD 600 m");
        test_abs(s.s[2].to, 690, 1e-9, "drop to the trough, MD 690 m");
    }
    sections_free(&s);
}

/* A turn at constant 30 deg inclination, 4 deg of azimuth per 30 m. */
static void test_turn(void)
{
    struct build b = {0};
    struct sections s;

    add(&b, 10, 0, 0);
    add(&b, 10, 3, 0);
    add(&b, 10, 0, 0);
    add(&b, 20, 0, 4);
    add(&b, 10, 0, 0);
    s = find(&b, 0);
    test_ok(s.n == 2, "a build and a turn");
    if (s.n == 2) {
        test_ok(s.s[0].kind == SECTION_TURN, "the turn first (its dogleg is larger)");
        test_abs(s.s[0].from, 900, 1e-9, "turn from MD 900 m");
        test_abs(s.s[0].to, 1500, 1e-9, "turn to MD 1500 m");
        /* each interval: dogleg = 2 asin(sin(30 deg) sin(2 deg)) at constant inclination */
        test_rel(s.s[0].dogleg, 20 * 2 * asin(sin(30 * DEG) * sin(2 * DEG)), 1e-9,
                 "turn dogleg 20 x 2 asin(sin 30 sin 2)");
        test_abs(s.s[0].azi_to / DEG, 90 + 80, 1e-9, "turn ends at azimuth 170 deg");
    }
    sections_free(&s);
    test_str(section_kind_name(SECTION_DROP), "drop", "kind names");
}

int main(void)
{
    test_build_drop();
    test_none();
    test_hold();
    test_reversal();
    test_turn();
    return test_done();
}
