/* Unit tests for units.c: parsing quantities into SI, errors, display units. */
#include <stdio.h>
#include <string.h>

#include "testlib.h"
#include "units.h"

#define PI 3.14159265358979323846

struct good {
    const char *text;
    enum unit_kind kind;
    double want; /* SI */
};

/*
 * Expected SI values from the exact unit definitions (NIST SP 811 appendix
 * B: ft = 0.3048 m, in = 0.0254 m, lb = 0.45359237 kg, lbf = 4.4482216152605 N,
 * US gal = 3.785411784 L) and the examples.
 */
static const struct good goods[] = {
    {"740.5 m", UNIT_LENGTH, 740.5},
    {"740.5", UNIT_LENGTH, 740.5},                /* bare = SI */
    {"2429 ft", UNIT_LENGTH, 2429 * 0.3048},      /* 740.3592 m */
    {"2429ft", UNIT_LENGTH, 2429 * 0.3048},       /* no space */
    {"  6.625 in ", UNIT_LENGTH, 6.625 * 0.0254}, /* blanks around */
    {"127 mm", UNIT_LENGTH, 0.127},
    {"1.5 km", UNIT_LENGTH, 1500},
    {"29.41 ppf", UNIT_LINEAR_MASS, 29.41 * 0.45359237 / 0.3048}, /* doc/validation.md: exact ppf */
    {"1 lb/ft", UNIT_LINEAR_MASS, 0.45359237 / 0.3048},
    {"7.22 kg/m", UNIT_LINEAR_MASS, 7.22},
    {"1.2 sg", UNIT_DENSITY, 1200},
    {"10 ppg", UNIT_DENSITY, 10 * 0.45359237 / 3.785411784e-3}, /* 1198.26 kg/m3 */
    {"1.03 g/cm3", UNIT_DENSITY, 1030},
    {"220000 MPa", UNIT_PRESSURE, 220e9}, /* thesis: E = 220000 MPa */
    {"5000 psi", UNIT_PRESSURE, 5000 * 4.4482216152605 / (0.0254 * 0.0254)},
    {"30 deg", UNIT_ANGLE, 30 * PI / 180},
    {"30", UNIT_ANGLE, 30 * PI / 180}, /* bare angle = degrees */
    {"0.5 rad", UNIT_ANGLE, 0.5},
    {"0.1 m/s", UNIT_VELOCITY, 0.1},
    {"6 m/min", UNIT_VELOCITY, 0.1},
    {"3 mm/s", UNIT_VELOCITY, 0.003},
    {"0.001 m/s^2", UNIT_ACCEL, 0.001},
    {"500 kg", UNIT_MASS, 500},
    {"1000 lbm", UNIT_MASS, 453.59237},
    {"2 t", UNIT_MASS, 2000},
    {"1981 N", UNIT_FORCE, 1981},
    {"445 lbf", UNIT_FORCE, 445 * 4.4482216152605}, /* 1979.46 N */
    {"92.5 kN", UNIT_FORCE, 92500},
    {"277310 N/m", UNIT_STIFFNESS, 277310}, /* thesis Table 6 spring */
    {"1 lbf/in", UNIT_STIFFNESS, 4.4482216152605 / 0.0254},
    {"300 Ns/m", UNIT_DAMPING, 300},
    {"300 N*s/m", UNIT_DAMPING, 300},
    {"2.5 min", UNIT_TIME, 150},
    {"20 ms", UNIT_TIME, 0.02},
    {"1 h", UNIT_TIME, 3600},
    {"1000 mm2", UNIT_AREA, 1e-3},
    {"1 in2", UNIT_AREA, 0.00064516},
    {"3 deg/30m", UNIT_CURVATURE, 3 * PI / 180 / 30},
    {"3 deg/30 m", UNIT_CURVATURE, 3 * PI / 180 / 30}, /* blanks inside the unit */
    {"-1.5e3 m", UNIT_LENGTH, -1500},
    {"+2.", UNIT_LENGTH, 2},
    {".5", UNIT_NONE, 0.5},
    {"5 mpa", UNIT_PRESSURE, 5e6}, /* case-insensitive fallback when unambiguous */
};

struct bad {
    const char *text;
    enum unit_kind kind;
    const char *msg; /* must appear in the message */
    int col;         /* expected error column */
};

static const struct bad bads[] = {
    {"5 furlongs", UNIT_LENGTH,
     "unknown length unit 'furlongs' in '5 furlongs' (accepted: m, mm, cm, km, ft, in)", 3},
    {"", UNIT_LENGTH, "expected a quantity, got ''", 1},
    {"   ", UNIT_FORCE, "expected a quantity", 1},
    {"abc", UNIT_LENGTH, "'abc' is not a number", 1},
    {"nan", UNIT_LENGTH, "'nan' is not a finite number", 1},
    {"NaN m", UNIT_LENGTH, "not a finite number", 1},
    {"inf", UNIT_FORCE, "'inf' is not a finite number", 1},
    {"-inf N", UNIT_FORCE, "not a finite number", 1},
    {"1e400", UNIT_LENGTH, "'1e400' is out of range", 1},
    {"-1e400 m", UNIT_LENGTH, "out of range", 1},
    {"1e308 km", UNIT_LENGTH, "out of range", 1}, /* finite number, infinite in SI */
    {"0x10", UNIT_LENGTH, "not a decimal number", 1},
    {"12 m x", UNIT_LENGTH, "unknown length unit", 4},
    {"12..5", UNIT_LENGTH, "unknown length unit", 4},
    {"5 kg", UNIT_LENGTH, "'5 kg' is a mass, expected a length", 3},
    {"5 m", UNIT_NONE, "'5 m' must be a bare number", 3},
    {"30 m", UNIT_ANGLE, "is a length, expected a angle", 4},
    {"5 ppf", UNIT_DENSITY, "is a mass per length, expected a density", 3},
};

int main(void)
{
    char what[1200], err[512];
    size_t i;
    double v, f;
    int col;

    for (i = 0; i < sizeof goods / sizeof goods[0]; i++) {
        snprintf(what, sizeof what, "parse '%s'", goods[i].text);
        v = -12345;
        if (units_parse(goods[i].text, goods[i].kind, &v, err, sizeof err, &col) != 0) {
            snprintf(what, sizeof what, "parse '%s' (failed: %s)", goods[i].text, err);
            test_ok(0, what);
            continue;
        }
        test_rel(v, goods[i].want, 1e-12, what);
    }
    for (i = 0; i < sizeof bads / sizeof bads[0]; i++) {
        int rc;
        err[0] = '\0';
        col = -1;
        v = 42;
        rc = units_parse(bads[i].text, bads[i].kind, &v, err, sizeof err, &col);
        snprintf(what, sizeof what, "reject '%s': message has \"%s\" (got \"%s\")", bads[i].text,
                 bads[i].msg, err);
        test_ok(rc == -1 && strstr(err, bads[i].msg) != NULL, what);
        snprintf(what, sizeof what, "reject '%s': column %d (got %d), value untouched",
                 bads[i].text, bads[i].col, col);
        test_ok(col == bads[i].col && v == 42, what);
    }

    /* ppf factor: lb/ft = 0.45359237/0.3048 = 1.48816394 kg/m (doc/validation.md, Downscaling). */
    test_ok(units_factor(UNIT_LINEAR_MASS, "ppf", &f) == 0, "ppf is a linear-mass unit");
    test_abs(f, 1.48816394, 5e-9, "ppf = 1.48816394 kg/m");
    test_ok(units_factor(UNIT_LENGTH, "ppf", &f) == -1, "ppf is not a length unit");

    /* Default unit: a bare number in a column headed "MD (ft)". */
    test_ok(units_parse_in("100", UNIT_LENGTH, "ft", &v, err, sizeof err, NULL) == 0 &&
                fabs(v - 30.48) < 1e-12,
            "bare 100 with default ft = 30.48 m");
    test_ok(units_parse_in("100 m", UNIT_LENGTH, "ft", &v, err, sizeof err, NULL) == 0 &&
                fabs(v - 100) < 1e-12,
            "an explicit unit beats the default");
    test_ok(units_parse_in("1", UNIT_LENGTH, "furlong", &v, err, sizeof err, NULL) == -1 &&
                strstr(err, "unknown length unit 'furlong'") != NULL,
            "a bad default unit is rejected");

    /* Display units. */
    test_str(units_name(UNIT_LENGTH, UNITS_SI), "m", "length SI display unit");
    test_str(units_name(UNIT_LENGTH, UNITS_FIELD), "ft", "length field display unit");
    test_str(units_name(UNIT_CURVATURE, UNITS_SI), "deg/30m", "DLS SI display unit");
    test_str(units_name(UNIT_CURVATURE, UNITS_FIELD), "deg/100ft", "DLS field display unit");
    test_str(units_name(UNIT_LINEAR_MASS, UNITS_FIELD), "ppf", "linear mass field unit");
    test_str(units_name(UNIT_NONE, UNITS_FIELD), "", "dimensionless has no unit");
    /* 3 deg/30 m = 3 * 30.48/30 deg/100 ft = 3.048 deg/100 ft (100 ft = 30.48 m). */
    test_abs(units_display(3 * PI / 180 / 30, UNIT_CURVATURE, UNITS_FIELD), 3.048, 1e-12,
             "3 deg/30m = 3.048 deg/100ft");
    test_abs(units_display(0.3048, UNIT_LENGTH, UNITS_FIELD), 1.0, 1e-15, "0.3048 m = 1 ft");
    test_abs(units_display(PI, UNIT_ANGLE, UNITS_SI), 180.0, 1e-12, "angles display in degrees");
    test_abs(units_from_si(1000, "kN"), 1.0, 1e-15, "units_from_si 1000 N = 1 kN");
    test_abs(units_to_si(1, "ppg"), 119.8264273, 1e-6, "units_to_si 1 ppg = 119.826 kg/m3");
    test_ok(isnan(units_from_si(1, "furlong")), "units_from_si unknown unit is NaN");
    test_ok(units_kind_of("lbf") == UNIT_FORCE, "lbf is a force");
    test_ok(units_kind_of("md") == UNIT_NONE, "md is not a unit");
    {
        char buf[64];
        test_str(units_format(buf, sizeof buf, 740.5, UNIT_LENGTH, UNITS_SI, 1), "740.5 m",
                 "format 740.5 m");
        test_str(units_format(buf, sizeof buf, 30.48, UNIT_LENGTH, UNITS_FIELD, 1), "100.0 ft",
                 "format 30.48 m in field units");
        /* A design without field.trip leaves the trip NaN: never print "nan m/s". */
        test_str(units_format(buf, sizeof buf, NAN, UNIT_VELOCITY, UNITS_SI, 5), "(not given)",
                 "format of a quantity not given");
    }
    test_str(units_accepted(UNIT_ANGLE), "rad, deg", "accepted angle units");
    /* The shared parser of whole numbers and ranges (options and design values, issue 17). */
    {
        char msg[256];
        long n = -7;
        test_ok(units_parse_int("42", 0, 100, &n, msg, sizeof msg) == 0 && n == 42, "int 42");
        test_ok(units_parse_int(" -3 ", -5, 5, &n, msg, sizeof msg) == 0 && n == -3, "int -3");
        test_ok(units_parse_int("0x10", 0, 100, &n, msg, sizeof msg) < 0, "int: hex refused");
        test_str(msg, "must be a whole number, got '0x10'", "int: hex message");
        test_ok(units_parse_int("1.5", 0, 100, &n, msg, sizeof msg) < 0, "int: fraction refused");
        test_ok(units_parse_int("1e3", 0, 10000, &n, msg, sizeof msg) < 0, "int: exponent refused");
        test_ok(units_parse_int("", 0, 100, &n, msg, sizeof msg) < 0, "int: empty refused");
        test_ok(units_parse_int("\t5", 0, 100, &n, msg, sizeof msg) < 0, "int: tab refused");
        test_ok(units_parse_int("99999999999999999999", 0, 2147483647L, &n, msg, sizeof msg) < 0,
                "int: overflow refused, not clamped");
        test_str(msg, "must be between 0 and 2147483647, got '99999999999999999999'",
                 "int: overflow message");
        test_ok(units_parse_int("101", 0, 100, &n, msg, sizeof msg) < 0 && n == -3,
                "int: out of range leaves *out");
        test_ok(units_check_range(0.5, "0.5", UNIT_NONE, 0, 1, 0, NULL, msg, sizeof msg) == 0,
                "range: 0.5 in [0, 1]");
        test_ok(units_check_range(0, "0", UNIT_NONE, 0, 1, 0, NULL, msg, sizeof msg) == 0,
                "range: closed lower bound");
        test_ok(units_check_range(0, "0", UNIT_NONE, 0, HUGE_VAL, UNITS_OPEN_LO, NULL, msg,
                                  sizeof msg) < 0,
                "range: open lower bound");
        test_str(msg, "must be positive, got '0'", "range: positive message");
        test_ok(units_check_range(2, "2 m", UNIT_LENGTH, 0, 2, UNITS_OPEN_HI, "hint", msg,
                                  sizeof msg) < 0,
                "range: open upper bound");
        test_str(msg, "must be below 2 m, got '2 m'; hint", "range: below message with hint");
        test_ok(units_check_range(1e-320, "1e-320", UNIT_NONE, 1, 1e5, 0, NULL, msg, sizeof msg) <
                    0,
                "range: a subnormal factor refused");
        test_str(msg, "must be between 1 and 100000, got '1e-320'", "range: between message");
    }
    /* WITSML uom symbols are case-sensitive: units_factor_exact takes "m", never "M" */
    {
        double fx = 0;
        test_ok(units_factor_exact(UNIT_LENGTH, "m", &fx) == 0 && fx == 1.0 &&
                    units_factor_exact(UNIT_LENGTH, "ft", &fx) == 0 && fx == 0.3048,
                "units_factor_exact: m and ft");
        test_ok(units_factor_exact(UNIT_LENGTH, "M", &fx) != 0 &&
                    units_factor_exact(UNIT_LENGTH, "FT", &fx) != 0,
                "units_factor_exact: M and FT refused");
    }
    return test_done();
}
