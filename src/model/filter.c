/* Running median and zero-phase Butterworth low-pass (see filter.h). */
#include "filter.h"

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* One second-order section, direct form II transposed. */
struct biquad {
    double b0, b1, b2, a1, a2;
};

size_t filter_work_len(size_t n)
{
    return 3 * n + FILTER_MAX_DESPIKE + 8;
}

int filter_despike(double *x, size_t n, int w, double *work)
{
    double *win = work + n;
    size_t i, h;

    if (w < 1 || w > FILTER_MAX_DESPIKE || w % 2 == 0)
        return -1;
    h = (size_t)w / 2;
    memcpy(work, x, n * sizeof *x);
    for (i = 0; i < n; i++) {
        size_t lo = i > h ? i - h : 0, hi = i + h < n ? i + h : n - 1, j, m = 0;
        for (j = lo; j <= hi; j++) {
            double v = work[j];
            size_t k = m++;
            if (isnan(v)) {
                m--;
                continue;
            }
            while (k > 0 && win[k - 1] > v) { /* insertion sort: the window is short */
                win[k] = win[k - 1];
                k--;
            }
            win[k] = v;
        }
        if (!isnan(work[i]) && m > 0)
            x[i] = m % 2 ? win[m / 2] : 0.5 * (win[m / 2 - 1] + win[m / 2]);
    }
    return 0;
}

/* The two sections of the 4th-order Butterworth low-pass at fc of fs (see filter.h). */
static void design(double fc, double fs, struct biquad s[2])
{
    double k = tan(M_PI * fc / fs);
    int i;

    for (i = 0; i < 2; i++) {
        double q = 1.0 / (2.0 * cos(M_PI * (2 * i + 1) / 8.0));
        double norm = 1.0 / (1.0 + k / q + k * k);
        s[i].b0 = k * k * norm;
        s[i].b1 = 2.0 * s[i].b0;
        s[i].b2 = s[i].b0;
        s[i].a1 = 2.0 * (k * k - 1.0) * norm;
        s[i].a2 = (1.0 - k / q + k * k) * norm;
    }
}

/* One pass of section s over y[0..n) in place, from the steady state of y[0] (DC gain 1). */
static void pass(const struct biquad *s, double *y, size_t n)
{
    double z2 = (s->b2 - s->a2) * y[0], z1 = (s->b1 - s->a1) * y[0] + z2;
    size_t i;

    for (i = 0; i < n; i++) {
        double x = y[i], out = s->b0 * x + z1;
        z1 = s->b1 * x - s->a1 * out + z2;
        z2 = s->b2 * x - s->a2 * out;
        y[i] = out;
    }
}

/* Reverse y[0..n) in place. */
static void reverse(double *y, size_t n)
{
    size_t i;

    for (i = 0; i < n / 2; i++) {
        double t = y[i];
        y[i] = y[n - 1 - i];
        y[n - 1 - i] = t;
    }
}

/* Bridge blank samples of x linearly into y (held at the ends); 0 when all are blank. */
static int bridge(const double *x, double *y, size_t n)
{
    size_t i, last = (size_t)-1;

    for (i = 0; i < n; i++) {
        if (isnan(x[i]))
            continue;
        if (last == (size_t)-1) {
            size_t j;
            for (j = 0; j < i; j++)
                y[j] = x[i];
        } else {
            size_t j;
            for (j = last + 1; j < i; j++)
                y[j] = x[last] + (x[i] - x[last]) * (double)(j - last) / (double)(i - last);
        }
        y[i] = x[i];
        last = i;
    }
    if (last == (size_t)-1)
        return 0;
    for (i = last + 1; i < n; i++)
        y[i] = x[last];
    return 1;
}

int filter_lowpass(double *x, size_t n, double fc, double fs, double *work)
{
    struct biquad s[2];
    size_t pad, i, m;
    double *y = work;

    if (n < 2 || !(fs > 0) || !(fc > 0) || !(fc < 0.5 * fs))
        return -1;
    pad = (size_t)ceil(FILTER_PAD_PERIODS * fs / fc);
    if (pad > n - 1)
        pad = n - 1;
    m = n + 2 * pad;
    if (!bridge(x, y + pad, n))
        return 0;
    /* odd reflection: y(-k) = 2 y(0) - y(k), y(n-1+k) = 2 y(n-1) - y(n-1-k) */
    for (i = 1; i <= pad; i++) {
        y[pad - i] = 2.0 * y[pad] - y[pad + i];
        y[pad + n - 1 + i] = 2.0 * y[pad + n - 1] - y[pad + n - 1 - i];
    }
    design(fc, fs, s);
    pass(&s[0], y, m);
    pass(&s[1], y, m);
    reverse(y, m);
    pass(&s[0], y, m);
    pass(&s[1], y, m);
    reverse(y, m);
    for (i = 0; i < n; i++)
        if (!isnan(x[i]))
            x[i] = y[pad + i];
    return 0;
}
