/*
 * Unit tests for report.c's cairo-free data: the section profile page 2
 * draws (issue 14) is the design's own flattening against the departure from
 * the section top, which grows along a build even where the well turns back
 * toward the wellhead and its closure sqrt(N^2 + E^2) falls.
 */
#include <math.h>
#include <stdlib.h>

#include "design.h"
#include "job.h"
#include "report.h"
#include "testlib.h"
#include "trajectory.h"

#define VOLVE SRCDIR "/tests/data/render/volve-f12.yaml"

/* Page 2's profile of the Volve-like design (15/9-F-12, MD 2650-3030 m). */
static void test_volve_profile(void)
{
    struct job_opts o;
    struct job j;
    struct diag d;
    struct traj_point top, bot;
    double *dep, *tvd;
    size_t n, i, up = 0, k2670 = 0;

    job_opts_init(&o);
    diag_clear(&d);
    if (!test_ok(job_load(&j, VOLVE, &o, &d) == 0 && job_run(&j, JOB_PROFILE, &d) == 0,
                 "Volve-like job with its profile runs")) {
        printf("# %s\n", d.msg);
        job_free(&j);
        return;
    }
    dep = malloc(j.prof->n * sizeof *dep);
    tvd = malloc(j.prof->n * sizeof *tvd);
    n = report_section_profile(&j, dep, tvd);
    test_ok(n == j.prof->n && n == 15, "15 profile points (2650, 13 stations, 3030)");
    test_ok(dep[0] == 0, "departure starts at 0 at the section top");
    for (i = 1; i < n; i++) {
        up += dep[i] > dep[i - 1] && tvd[i] > tvd[i - 1];
        if (fabs(j.prof->md[i] - 2670) < 1e-9)
            k2670 = i;
    }
    test_ok(up == n - 1, "departure and TVD increase monotonically along the section");
    /* python3 over tests/data/render/volve-f12-survey.csv, stations 2670..3030 m:
       sum of dMD (cos i1 - cos i2) / (i2 - i1), each interval a circular arc in its own
       vertical plane, = 242.948 m */
    test_rel(dep[n - 1] - dep[k2670], 242.948, 2e-5, "departure 2670-3030 m = 242.948 m");
    /* the closure from the tie-in falls over the section (the old page 2's curl) */
    test_ok(traj_at(j.des->traj, 2650, &top) == 0 && traj_at(j.des->traj, 3030, &bot) == 0 &&
                hypot(bot.north, bot.east) < hypot(top.north, top.east) - 50,
            "the closure falls by more than 50 m over the same section");
    free(dep);
    free(tvd);
    job_free(&j);
}

int main(void)
{
    test_volve_profile();
    return test_done();
}
