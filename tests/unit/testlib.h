/*
 * Minimal test helpers: each check prints one "ok N - what" or
 * "not ok N - what (details)" line; test_done() returns the exit status.
 */
#ifndef BENDRIG_TESTLIB_H
#define BENDRIG_TESTLIB_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int test_n, test_failed;

/* Record one check. */
__attribute__((unused)) static int test_ok(int cond, const char *what)
{
    test_n++;
    if (!cond)
        test_failed++;
    printf("%sok %d - %s\n", cond ? "" : "not ", test_n, what);
    return cond;
}

/* got equals want within relative tolerance tol (absolute when want is 0). */
__attribute__((unused)) static int test_rel(double got, double want, double tol, const char *what)
{
    double err = want != 0 ? fabs(got - want) / fabs(want) : fabs(got);
    int ok = isfinite(got) && err <= tol;

    test_n++;
    if (!ok)
        test_failed++;
    if (ok)
        printf("ok %d - %s\n", test_n, what);
    else
        printf("not ok %d - %s (got %.10g, want %.10g, rel err %.3g > %.3g)\n", test_n, what,
               got, want, err, tol);
    return ok;
}

/* got equals want within absolute tolerance tol. */
__attribute__((unused)) static int test_abs(double got, double want, double tol, const char *what)
{
    int ok = isfinite(got) && fabs(got - want) <= tol;

    test_n++;
    if (!ok)
        test_failed++;
    if (ok)
        printf("ok %d - %s\n", test_n, what);
    else
        printf("not ok %d - %s (got %.10g, want %.10g, |err| %.3g > %.3g)\n", test_n, what, got,
               want, fabs(got - want), tol);
    return ok;
}

/* Strings equal. */
__attribute__((unused)) static int test_str(const char *got, const char *want, const char *what)
{
    int ok = got != NULL && strcmp(got, want) == 0;

    test_n++;
    if (!ok)
        test_failed++;
    if (ok)
        printf("ok %d - %s\n", test_n, what);
    else
        printf("not ok %d - %s (got \"%s\", want \"%s\")\n", test_n, what, got ? got : "(null)",
               want);
    return ok;
}

/* Exit status for main(). */
__attribute__((unused)) static int test_done(void)
{
    printf("1..%d\n", test_n);
    return test_failed ? 1 : 0;
}

#endif
