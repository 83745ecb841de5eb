/*
 * Noise filters for rig logs (thesis 8.1.3: "Filters can also be applied in
 * the LabVIEW to reduce noise"; the winch's drive pulses and the mains hum
 * in the load cells, Sjoberg 2014), used on the measured loads and, the
 * low-pass, on the simulated loads too, so the two are compared alike.
 *
 * Despiking: a running median of w samples (w odd), centred, the window cut
 * at the ends; blank samples (NAN) are left out of each window.
 *
 * Low-pass: a 4th-order Butterworth filter made by the bilinear transform
 * with the cut-off prewarped, as two second-order sections with
 *   K = tan(pi fc / fs),  Q = 1 / (2 cos(pi/8)) and 1 / (2 cos(3 pi/8)),
 *   H(z) = K^2 (1 + z^-1)^2 / ((1 + K/Q + K^2) + 2 (K^2 - 1) z^-1 + (1 - K/Q + K^2) z^-2),
 * whose magnitude is |H(f)|^2 = 1 / (1 + (tan(pi f / fs) / K)^8) (Oppenheim
 * and Schafer, Discrete-Time Signal Processing, 7.1).  It is run forward and
 * then backward (zero phase: no delay; the gain of both passes is |H|^2),
 * the signal extended at each end by its odd reflection of
 * FILTER_PAD_PERIODS cut-off periods (at most the signal's length) and each
 * pass started at the steady state of its first value, so the ends do not
 * ring.  Blank samples are bridged linearly for the filter and stay blank.
 * Samples are taken as evenly spaced at fs.  Nothing here allocates: the
 * caller passes a work array of filter_work_len(n) doubles.
 */
#ifndef BENDRIG_FILTER_H
#define BENDRIG_FILTER_H

#include <stddef.h>

/* Longest running median, in samples. */
#define FILTER_MAX_DESPIKE 1001
/* Odd-reflection padding at each end of the low-pass, in cut-off periods. */
#define FILTER_PAD_PERIODS 3.0

/* Doubles of work the filters need for n samples. */
size_t filter_work_len(size_t n);

/* Running median of w samples (odd, 1..FILTER_MAX_DESPIKE) over x[0..n), in place.  0 or -1. */
int filter_despike(double *x, size_t n, int w, double *work);

/*
 * Zero-phase 4th-order Butterworth low-pass of x[0..n) (sampled at fs Hz)
 * at fc Hz, in place.  0, or -1 when fc is not in (0, fs / 2) or n < 2.
 */
int filter_lowpass(double *x, size_t n, double fc, double fs, double *work);

#endif
