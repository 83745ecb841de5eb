/*
 * LabVIEW rig logs: the LVM and TDMS readers on public files (the values
 * their own readers' tests check), on the LabVIEW run made by
 * tests/data/labview/make-run.py, on broken files (refused with the place),
 * the channel mapping and calibration, and the filters against closed forms.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chanfile.h"
#include "chanfile-read.h"
#include "filter.h"
#include "fit.h"
#include "infile.h"
#include "lvm.h"
#include "riglog.h"
#include "tdms.h"
#include "testlib.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define DATA SRCDIR "/tests/data/labview/"

/* Read a public or made file; NULL on failure (printed). */
static struct chanfile *read_file(const char *name)
{
    char path[4096];
    struct diag d;
    struct chanfile *f;
    int known;

    diag_clear(&d);
    snprintf(path, sizeof path, DATA "%s", name);
    f = chanfile_read(path, &known, &d);
    if (f == NULL)
        printf("# %s: %s\n", name, d.msg);
    return f;
}

/* Channel k's sample i value (NAN when absent). */
static double val(const struct chanfile *f, const char *group, const char *name, size_t i)
{
    const struct chanfile_chan *c = f != NULL ? chanfile_find(f, group, name) : NULL;
    return c != NULL && i < c->n ? c->y[i] : NAN;
}

/* lvm_read's tests (tests/test_all.py) and the files' Samples headers. */
static void test_lvm_public(void)
{
    struct chanfile *f = read_file("public/short.lvm");
    test_ok(f != NULL && f->nch == 2 && f->ch[0].count == 10, "short.lvm: 2 channels, 10 samples");
    test_abs(val(f, "", "Excitation (Trigger)", 0), 0.914018, 1e-12, "short.lvm decimal comma");
    test_rel(f ? f->ch[0].dt : NAN, 3.90625e-5, 1e-12, "short.lvm Delta_X");
    test_str(f ? f->ch[1].unit : NULL, "m/s^2", "short.lvm Y_Unit_Label");
    chanfile_free(f);
    f = read_file("public/with_empty_fields.lvm");
    test_ok(f != NULL && f->nch == 7, "with_empty_fields.lvm: 7 channels");
    test_abs(val(f, "", "Dev0/Ai0 1", 0), -0.011923, 1e-12, "with_empty_fields [0,7]");
    test_ok(f != NULL && f->ch[2].count == 0 && f->ch[0].count == 7,
            "empty channels have no samples (Samples 0)");
    chanfile_free(f);
    f = read_file("public/multi_time_column.lvm");
    test_ok(f != NULL && f->nch == 2, "multi_time_column.lvm: 2 channels (X columns skipped)");
    test_abs(val(f, "", "Voltage", 0), -0.035229, 1e-12, "multi [0,1]");
    test_abs(val(f, "", "Acceleration", 0), 0.532608, 1e-12, "multi [0,3]");
    chanfile_free(f);
    f = read_file("public/no_decimal_separator.lvm");
    test_abs(val(f, "", "ax", 0), -0.008807, 1e-12, "no_decimal_separator [0,1]");
    chanfile_free(f);
    f = read_file("public/with_comments.lvm");
    test_ok(f != NULL && f->nch == 3 && f->ch[0].count == 9, "with_comments: 3 channels, 9 rows");
    test_abs(f ? f->ch[0].y[0] : NAN, 1.833787, 1e-12, "with_comments [0,1]");
    chanfile_free(f);
}

/* npTDMS's tests (nptdms/test/test_example_files.py). */
static void test_tdms_public(void)
{
    static const double phase[10] = {0.0000000, 0.0634176, 0.1265799, 0.1892325, 0.2511234,
                                     0.3120033, 0.3716271, 0.4297548, 0.4861524, 0.5405928};
    const char *g = "07/09/2012 06:58:23 PM - Digital Input - Decimated Data_Level1";
    struct chanfile *f = read_file("public/Digital_Input.tdms");
    struct diag d;
    int i, known, ok = 1;

    for (i = 0; i < 10; i++)
        ok &= val(f, g, "Dev1_port3_line7 - line 0", (size_t)i) == (double)(i % 2);
    test_ok(ok, "Digital_Input.tdms: decimated channel 0, 1, 0, 1, ...");
    test_ok(f != NULL && f->ngroups == 3 && f->nch == 3, "Digital_Input.tdms: 3 groups, 3 channels");
    test_ok(f != NULL && f->ch[0].count == 20000 && f->ch[1].count == 400 && f->ch[2].count == 8,
            "Digital_Input.tdms: 20000, 400 and 8 samples (10 s at each rate)");
    chanfile_free(f);
    f = read_file("public/big_endian.tdms");
    for (i = 0, ok = 1; i < 10; i++)
        ok &= fabs(val(f, "Measured Data", "Phase sweep", (size_t)i) - phase[i]) < 5e-8;
    test_ok(ok, "big_endian.tdms: Phase sweep's first ten values");
    test_ok(f != NULL && f->nch == 2 && f->ch[0].count == 3500, "big_endian.tdms: 2 x 3500");
    chanfile_free(f);
    diag_clear(&d);
    f = chanfile_read(DATA "public/raw1.tdms", &known, &d);
    test_ok(f == NULL && strstr(d.msg, "DAQmx") != NULL && strstr(d.msg, "at byte 4") != NULL,
            "raw1.tdms (DAQmx raw data) refused at byte 4");
    chanfile_free(f);
}

/* The made run: both files hold the same 1601 samples of three channels. */
static void test_run_files(void)
{
    struct chanfile *a = read_file("run.lvm"), *b = read_file("run.tdms");
    size_t i, k;
    int same = a != NULL && b != NULL && a->nch == 3 && b->nch == 3;

    for (k = 0; same && k < 3; k++) {
        same = a->ch[k].n == 1601 && b->ch[k].n == 1601;
        for (i = 0; same && i < 1601; i++)
            same = fabs(a->ch[k].y[i] - b->ch[k].y[i]) < 1e-6 &&
                   fabs(chanfile_time(&a->ch[k], i) - chanfile_time(&b->ch[k], i)) < 1e-9;
    }
    test_ok(same, "run.lvm (2 segments, decimal comma) and run.tdms (3 segments, interleaved, "
                  "incremental) hold the same samples");
    chanfile_free(a);
    chanfile_free(b);
}

/* Parse a TDMS buffer; the message (or "" when it parsed). */
static const char *tdms_msg(const unsigned char *buf, size_t len, struct diag *d)
{
    struct chanfile *f;

    diag_clear(d);
    f = tdms_parse(buf, len, "t.tdms", d);
    chanfile_free(f);
    return f != NULL ? "" : d->msg;
}

/* Truncations, lengths past the end, absurd counts. */
static void test_tdms_bad(void)
{
    unsigned char *buf, *c;
    size_t len, cut, refused = 0, tries = 0;
    struct diag d;

    diag_clear(&d);
    if (infile_read(DATA "run.tdms", CHANFILE_MAX_BYTES, (char **)&buf, &len, &d) < 0) {
        test_ok(0, "read run.tdms");
        return;
    }
    test_ok(strstr(tdms_msg(buf, 20, &d), "at byte 0 (segment 1): truncated lead-in") != NULL,
            "a cut lead-in is refused at byte 0");
    /* any cut inside a segment is refused; one at a segment's end is a shorter file */
    for (cut = 29; cut < len; cut += 97) {
        const char *m = tdms_msg(buf, cut, &d);
        tries++;
        refused += m[0] != '\0' ? strstr(m, "at byte ") != NULL : cut == 20108;
    }
    test_ok(refused == tries, "every cut inside a segment is refused with its byte offset");
    c = malloc(len);
    memcpy(c, buf, len);
    c[28] = c[29] = c[30] = c[31] = 0xFF; /* number of objects */
    test_ok(strstr(tdms_msg(c, len, &d), "at byte 28 (segment 1): 4294967295 objects cannot fit") !=
                NULL,
            "an absurd object count is refused");
    memcpy(c, buf, len);
    c[32] = c[33] = c[34] = 0x7F; /* the first path's length */
    test_ok(strstr(tdms_msg(c, len, &d), "runs past the") != NULL,
            "a string length past the end is refused");
    memcpy(c, buf, len);
    c[12] = 0xF0; /* next segment offset */
    c[17] = 0x01;
    test_ok(strstr(tdms_msg(c, len, &d), "at byte 12 (segment 1)") != NULL &&
                strstr(d.msg, "past the end of the file") != NULL,
            "a segment length past the end is refused");
    free(c);
    free(buf);
}

/* Parse an LVM text; the message ("" when it parsed). */
static const char *lvm_msg(const char *text, struct diag *d)
{
    struct chanfile *f;

    diag_clear(d);
    f = lvm_parse(text, strlen(text), "t.lvm", d);
    chanfile_free(f);
    return f != NULL ? "" : d->msg;
}

static void test_lvm_bad(void)
{
    const char *head = "LabVIEW Measurement\t\nSeparator\tTab\nX_Columns\tOne\n***End_of_Header***\n"
                       "\nChannels\t2\n***End_of_Header***\n";
    char buf[1024];
    struct diag d;

    snprintf(buf, sizeof buf, "%sX_Value\tA\tB\tComment\n0\t1\t2\n0,1,1,2\n", head);
    test_ok(strstr(lvm_msg(buf, &d), "looks comma-separated") != NULL && d.line == 10 &&
                d.col == 1,
            "a comma-separated row in a tab file: t.lvm:10:1");
    snprintf(buf, sizeof buf, "%sX_Value\tA\tB\tC\tComment\n0\t1\t2\t3\n", head);
    test_ok(strstr(lvm_msg(buf, &d), "the heading names 3 channels") != NULL && d.line == 8,
            "a heading of 3 channels under Channels 2: t.lvm:8");
    snprintf(buf, sizeof buf, "%s0\t1\t2\t3\n", head);
    test_ok(strstr(lvm_msg(buf, &d), "4 fields, but the segment has 2 channels") != NULL,
            "a row with a channel too many (no heading)");
    test_ok(strstr(lvm_msg("Date\t2024\n", &d), "not a LabVIEW measurement file") != NULL &&
                d.line == 1,
            "a file without the LabVIEW Measurement line");
    snprintf(buf, sizeof buf, "LabVIEW Measurement\nSeparator\tSemicolon\n***End_of_Header***\n");
    test_ok(strstr(lvm_msg(buf, &d), "Separator must be Tab or Comma") != NULL && d.line == 2,
            "an unknown Separator");
    snprintf(buf, sizeof buf, "%sX_Value\tA\tB\n0\t1\tnan\n", head);
    test_ok(strstr(lvm_msg(buf, &d), "must be a number, got 'nan'") != NULL, "nan is refused");
}

/* The mapping and the calibration table of run-lvm.yaml, built here. */
static void test_mapping(void)
{
    static struct riglog_spec s;
    static const double q[6] = {0, 1000, 2000, 3000, 4000, 5000};
    static const double r[6] = {0.0036667, 0.6696667, 1.3366667,
                                2.0036667, 2.6696667, 3.3366667};
    struct riglog *log;
    struct diag d;

    memset(&s, 0, sizeof s);
    snprintf(s.path, sizeof s.path, DATA "run.lvm");
    snprintf(s.design, sizeof s.design, "d.yaml");
    s.mapped = 1;
    snprintf(s.bpos.channel, sizeof s.bpos.channel, "Encoder");
    snprintf(s.bpos.unit, sizeof s.bpos.unit, "mm");
    snprintf(s.top.channel, sizeof s.top.channel, "Load Cell Top");
    s.top.scaled = 1;
    s.top.scale = 2000;
    snprintf(s.top.per, sizeof s.top.per, "V");
    s.top.offset = 12;
    snprintf(s.bottom.channel, sizeof s.bottom.channel, "Load Cell Bottom");
    s.bottom.ncal = 6;
    memcpy(s.bottom.cal_q, q, sizeof q);
    memcpy(s.bottom.cal_r, r, sizeof r);
    diag_clear(&d);
    log = riglog_read_spec(&s, &d);
    test_ok(log != NULL && log->n == 1601, "run.lvm mapped: 1601 samples");
    /* least squares q = a r + b through the six points (python3, lsq by hand):
       a = 1500.0856, b = -5.1431 N, RMS misfit 0.39644 N */
    test_rel(log ? log->cal[1].scale : NAN, 1500.0856383537755, 1e-9, "calibration scale");
    test_rel(log ? log->cal[1].offset : NAN, -5.1430660536598225, 1e-6, "calibration offset");
    test_rel(log ? log->cal[1].residual : NAN, 0.39643512634178923, 1e-6, "calibration residual");
    test_abs(log ? log->pos[1600] : NAN, 0.675, 1e-9, "encoder mm to m (the CSV's 0.675 m)");
    riglog_free(log);
    snprintf(s.top.channel, sizeof s.top.channel, "Load Cel Top");
    s.top.line = 7;
    s.top.col = 20;
    log = riglog_read_spec(&s, &d);
    test_ok(log == NULL && d.line == 7 && d.col == 20 &&
                strstr(d.msg, "its channels: 'Load Cell Top', 'Encoder', 'Load Cell Bottom'"),
            "a missing channel is located at its key and lists the channels");
    riglog_free(log);
    snprintf(s.top.channel, sizeof s.top.channel, "Load Cell Top");
    snprintf(s.time, sizeof s.time, "Encoder"); /* not a time: in mm */
    s.time_line = 5;
    s.time_col = 11;
    log = riglog_read_spec(&s, &d);
    test_ok(log == NULL && d.line == 5 && d.col == 11 && strstr(d.msg, "not a unit of time") != NULL,
            "a time channel in mm is refused at the time key");
    riglog_free(log);
}

/* An unmapped LabVIEW log: channels named as CSV columns, units from Y_Unit_Label. */
static void test_plain(void)
{
    struct diag d;
    struct riglog *log;

    diag_clear(&d);
    log = riglog_read(DATA "plain.lvm", &d);
    test_ok(log != NULL && log->n == 3 && log->bottom == NULL, "plain.lvm: 3 samples, top only");
    test_abs(log ? log->pos[2] : NAN, 0.002, 1e-15, "bpos in mm");
    test_abs(log ? log->top[2] : NAN, 5600, 1e-9, "hkl in kN");
    test_abs(log ? log->t[2] : NAN, 0.01, 1e-15, "time from X0 and Delta_X (X_Columns No)");
    riglog_free(log);
}

/* Amplitude of the sin(2 pi f t) part of x[lo, hi) (least squares on sin and cos). */
static double amplitude(const double *x, size_t lo, size_t hi, double f, double fs)
{
    double ss = 0, sc = 0;
    size_t i;

    for (i = lo; i < hi; i++) {
        ss += x[i] * sin(2 * M_PI * f * (double)i / fs);
        sc += x[i] * cos(2 * M_PI * f * (double)i / fs);
    }
    return 2.0 * sqrt(ss * ss + sc * sc) / (double)(hi - lo);
}

/*
 * The bilinear 4th-order Butterworth has |H|^2 = 1 / (1 + (tan(pi f/fs) /
 * tan(pi fc/fs))^8) per pass (Oppenheim and Schafer 7.1); forward and
 * backward, a pure sine's amplitude is multiplied by |H|^2: 1/2 at fc.
 */
static void test_filter(void)
{
    const double fs = 200, fc = 10;
    const double freqs[4] = {5, 10, 15, 50};
    size_t n = 4000, i;
    double *x = malloc(n * sizeof *x), *w = malloc(filter_work_len(n) * sizeof *w);
    int k;

    for (k = 0; k < 4; k++) {
        double f = freqs[k], r = tan(M_PI * f / fs) / tan(M_PI * fc / fs);
        char what[64];
        for (i = 0; i < n; i++)
            x[i] = 3.0 + sin(2 * M_PI * f * (double)i / fs);
        filter_lowpass(x, n, fc, fs, w);
        snprintf(what, sizeof what, "sine of %g Hz through the 10 Hz low-pass: |H|^2", f);
        test_abs(amplitude(x, 1000, 3000, f, fs), 1.0 / (1.0 + pow(r, 8)), 1e-4, what);
    }
    test_abs(x[0], 3.0, 1e-3, "the ends keep the level (no ringing at the start)");
    for (i = 0; i < n; i++)
        x[i] = 1.0;
    x[50] = 100;
    filter_despike(x, n, 5, w);
    test_abs(x[50], 1.0, 0, "a one-sample spike is removed by a 5-sample median");
    x[10] = 1, x[11] = 5, x[12] = 2, x[13] = 4, x[14] = 3;
    filter_despike(x, 20, 5, w);
    test_abs(x[12], 3.0, 0, "median of 1 5 2 4 3 is 3");
    test_ok(filter_lowpass(x, n, 100, fs, w) < 0 && filter_despike(x, n, 4, w) < 0,
            "a cut-off at Nyquist and an even median are refused");
    free(x);
    free(w);
}

int main(void)
{
    test_lvm_public();
    test_tdms_public();
    test_run_files();
    test_tdms_bad();
    test_lvm_bad();
    test_mapping();
    test_plain();
    test_filter();
    return test_done();
}
