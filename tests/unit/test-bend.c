/* The bend schedule (bend.h) against closed forms. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "angle.h"
#include "asbuilt.h"
#include "bend.h"
#include "testlib.h"

#define DEG (ANGLE_PI / 180)

/* One arc from inclination 0: R = L / theta, end at (R (1 - cos theta), 0, R sin theta). */
static void one_arc(void)
{
    double md[] = {0, 2}, inc[] = {0, 0.5};
    struct bend_schedule s;
    struct diag d;

    test_ok(bend_from_profile(2, md, inc, NULL, &s, &d) == 0, "one arc: schedule");
    test_ok(s.n == 1, "one arc: one bend");
    test_rel(s.b[0].radius, 4, 1e-12, "one arc: R = 2 m / 0.5 rad");
    test_rel(s.b[0].angle, 0.5, 1e-12, "one arc: angle");
    test_abs(s.b[0].end[0], 4 * (1 - cos(0.5)), 1e-12, "one arc: x = R (1 - cos a)");
    test_abs(s.b[0].end[2], 4 * sin(0.5), 1e-12, "one arc: z = R sin a");
    test_abs(s.tail, 0, 0, "one arc: no tail");
    test_ok(s.b[0].method == BEND_ROLL, "one arc: R 4 m is roll bending by default");
    bend_schedule_free(&s);
}

/* Straight, build, straight, drop: feeds, a rotation of 180 deg, and back to the profile. */
static void build_drop(void)
{
    double md[] = {0, 1, 2, 3, 4}, inc[] = {0.1, 0.1, 0.6, 0.6, 0.3};
    struct bend_limits lim = {1.0, 3.0, 0.5};
    struct bend_schedule s;
    struct bend_profile p;
    struct diag d;
    size_t i;

    test_ok(bend_from_profile(5, md, inc, &lim, &s, &d) == 0, "build-drop: schedule");
    test_ok(s.n == 2, "build-drop: two bends");
    test_rel(s.b[0].feed, 1, 1e-12, "build-drop: feed 1 m before the build");
    test_abs(s.b[0].rotation, 0, 0, "build-drop: a build turns 0 deg");
    test_rel(s.b[0].radius, 2, 1e-12, "build-drop: R 1 m / 0.5 rad");
    test_rel(s.b[1].feed, 1, 1e-12, "build-drop: feed 1 m before the drop");
    test_rel(s.b[1].rotation, ANGLE_PI, 1e-12, "build-drop: the drop turns the tube 180 deg");
    test_rel(s.b[1].radius, 1 / 0.3, 1e-12, "build-drop: R 1 m / 0.3 rad");
    test_ok(s.b[0].method == BEND_ROLL && s.b[1].method == BEND_INCREMENTAL,
            "build-drop: R 2 m roll, R 3.33 m above roll_max 3 m incremental");
    test_abs(s.b[0].start[0], sin(0.1), 1e-12, "build-drop: first tangent point after the feed");
    test_ok(s.planar, "build-drop: planar");
    test_ok(bend_profile(&s, &p, &d) == 0 && p.n == 5, "build-drop: back to 5 stations");
    for (i = 0; i < 5 && p.n == 5; i++) {
        test_abs(p.md[i], md[i], 1e-12, "build-drop: station MD");
        test_abs(p.inc[i], inc[i], 1e-12, "build-drop: station inclination");
    }
    bend_profile_free(&p);
    lim.min_radius = 2.5;
    bend_schedule_free(&s);
    bend_from_profile(5, md, inc, &lim, &s, &d);
    test_ok(s.b[0].method == BEND_TOO_TIGHT, "build-drop: R 2 m below min_radius 2.5 m");
    bend_schedule_free(&s);
}

/* Two 90 deg bends of R 1 m with a 90 deg rotation between: from (0, 0, 0) down z to
   (1, 0, 1) along x, then the plane turned about x: to (2, 1, 1). */
static void three_d(void)
{
    struct asbuilt_row row[2] = {{0, 0, 90 * DEG, 1, 0}, {0, 90 * DEG, 90 * DEG, 1, 0}};
    struct asbuilt a = {"", 2, row, 0.5};
    struct bend_schedule s;
    struct bend_profile p;
    struct diag d;

    test_ok(bend_from_asbuilt(&a, 0, NULL, &s, &d) == 0, "3D: schedule");
    test_abs(s.b[0].end[0], 1, 1e-12, "3D: first bend ends at x 1");
    test_abs(s.b[0].end[2], 1, 1e-12, "3D: ... z 1");
    test_abs(s.b[1].end[0], 2, 1e-12, "3D: second bend ends at x 2");
    test_abs(s.b[1].end[1], 1, 1e-12, "3D: ... y 1");
    test_abs(s.b[1].end[2], 1, 1e-12, "3D: ... z 1");
    test_abs(s.tail_end[1], 1.5, 1e-12, "3D: the tail goes on along y");
    test_rel(s.length, ANGLE_PI + 0.5, 1e-12, "3D: length 2 x pi / 2 + 0.5");
    test_ok(!s.planar, "3D: not planar");
    test_ok(bend_profile(&s, &p, &d) < 0 && strstr(d.msg, "planar") != NULL,
            "3D: a planar profile refuses a 90 deg rotation");
    bend_schedule_free(&s);
}

/* The schedule file: a good one, and an angle 0 that is not the last row. */
static void file(void)
{
    char path[] = "/tmp/test-bend-XXXXXX";
    int fd = mkstemp(path);
    FILE *fp = fd >= 0 ? fdopen(fd, "w") : NULL;
    struct asbuilt *a;
    struct diag d;

    if (!test_ok(fp != NULL, "file: a scratch file"))
        return;
    fputs("feed [mm],rotation [deg],angle [deg],radius [m]\n100,0,10,2\n0,180,5,3\n250,0,0,0\n",
          fp);
    fclose(fp);
    a = asbuilt_read(path, &d);
    test_ok(a != NULL && a->n == 2, "file: two bends");
    if (a != NULL) {
        test_rel(a->row[0].feed, 0.1, 1e-12, "file: feed in mm");
        test_rel(a->row[1].rotation, ANGLE_PI, 1e-12, "file: rotation in deg");
        test_rel(a->tail, 0.25, 1e-12, "file: the tail");
    }
    asbuilt_free(a);
    fp = fopen(path, "w");
    fputs("feed [m],rotation [deg],angle [deg],radius [m]\n0,0,0,0\n0,0,5,3\n0,0,0,0\n", fp);
    fclose(fp);
    a = asbuilt_read(path, &d);
    test_ok(a == NULL && d.line == 2 && strstr(d.msg, "tail") != NULL,
            "file: angle 0 before the last row is refused at its line");
    asbuilt_free(a);
    unlink(path);
}

int main(void)
{
    one_arc();
    build_drop();
    three_d();
    file();
    return test_done();
}
