/*
 * Quantities with units: parsing text such as "740.5 m", "29.41 ppf" or
 * "30 deg" into SI, and converting SI values back to display units.
 *
 * Inside bendrig everything is SI (m, kg, N, s, Pa) with angles in radians.
 * Units exist only at the edges: readers call units_parse(), writers call
 * units_from_si() or units_display().
 */
#ifndef BENDRIG_UNITS_H
#define BENDRIG_UNITS_H

#include <stddef.h>

/* The unit systems a quantity is shown in. */
enum unit_system { UNITS_SI, UNITS_FIELD };

/* What a quantity measures; each kind has its own list of accepted units. */
enum unit_kind {
    UNIT_NONE,             /* dimensionless: a bare number only */
    UNIT_LENGTH,           /* m, mm, cm, km, ft, in */
    UNIT_ANGLE,            /* rad, deg (a bare number is degrees) */
    UNIT_MASS,             /* kg, g, t, lbm, lb */
    UNIT_LINEAR_MASS,      /* kg/m, ppf (= lb/ft, 1.48816394 kg/m) */
    UNIT_DENSITY,          /* kg/m3, g/cm3, sg, ppg */
    UNIT_PRESSURE,         /* Pa, kPa, MPa, GPa, bar, psi */
    UNIT_VELOCITY,         /* m/s, mm/s, m/min, m/h, ft/s, ft/min */
    UNIT_ACCEL,            /* m/s^2, ft/s^2 */
    UNIT_FORCE,            /* N, kN, daN, lbf, klbf */
    UNIT_STIFFNESS,        /* N/m, kN/m, N/mm, lbf/in */
    UNIT_DAMPING,          /* N*s/m, Ns/m, kN*s/m, lbf*s/in */
    UNIT_TIME,             /* s, ms, min, h */
    UNIT_AREA,             /* m2, cm2, mm2, in2 (also m^2 ...) */
    UNIT_FORCE_PER_LENGTH, /* N/m, kN/m, lbf/ft (e.g. buoyed weight per metre) */
    UNIT_CURVATURE,        /* rad/m, 1/m, deg/30m, deg/100ft (dogleg severity) */
    UNIT_SECOND_MOMENT,    /* m4, cm4, mm4, in4 (area moment of inertia) */
    UNIT_FREQUENCY,        /* Hz, 1/s */
    UNIT_KIND_COUNT
};

/* Longest unit name, with its terminating NUL. */
#define UNITS_NAME_MAX 16

/*
 * Parse text as a number optionally followed by a unit of the given kind,
 * e.g. "740.5 m", "2429ft", " 6.625 in ".  A bare number is SI, except
 * angles, where a bare number is degrees.  Stores the SI value (angles in
 * radians) in *si and returns 0.  On error returns -1, writes a message
 * (lowercase, no full stop, quoting the value) to err (may be NULL) and the
 * 1-based character position of the problem in text to *errcol (may be
 * NULL).  Rejected: empty text, NaN, infinities, hexadecimal, overflow
 * (1e400), trailing garbage and unknown units; the message for an unknown
 * unit lists the units accepted for that kind.
 */
int units_parse(const char *text, enum unit_kind kind, double *si, char *err, size_t errlen,
                int *errcol);

/* Bound flags of units_check_range(): the bound itself is out of range. */
#define UNITS_OPEN_LO 4u
#define UNITS_OPEN_HI 8u

/*
 * Check that v (parsed from text, a quantity of kind) lies in [lo, hi]
 * (either bound may be -HUGE_VAL / HUGE_VAL; flags UNITS_OPEN_LO /
 * UNITS_OPEN_HI make it exclusive).  Returns 0, or -1 with a predicate
 * for the caller to put after the value's name in err: "must be between 0
 * and 1, got '1.4'" ("must be positive, got ..." when lo is an open 0 and
 * there is no upper bound); hint (may be NULL) ends it after "; ".
 */
int units_check_range(double v, const char *text, enum unit_kind kind, double lo, double hi,
                      unsigned flags, const char *hint, char *err, size_t errlen);

/*
 * Parse text as a decimal whole number in [min, max] into *out: optional
 * sign, digits, surrounding blanks; no hexadecimal, no fraction or
 * exponent.  Returns 0, or -1 with a predicate in err as for
 * units_check_range(): "must be a whole number, got '0x10'", or "must be
 * between MIN and MAX, got '...'" (also when the number overflows a long).
 */
int units_parse_int(const char *text, long min, long max, long *out, char *err, size_t errlen);

/*
 * As units_parse(), but a bare number is in default_unit (e.g. "ft" for a
 * column headed "MD (ft)"); default_unit NULL behaves like units_parse().
 * Returns -1 with a message when default_unit is not a unit of kind.
 */
int units_parse_in(const char *text, enum unit_kind kind, const char *default_unit, double *si,
                   char *err, size_t errlen, int *errcol);

/*
 * Look up a unit name of the given kind (exact spelling from the list above,
 * case-sensitive except that "M" never means "m": "MPa" and "mPa" differ);
 * stores how many SI units one of it is in *factor (e.g. ft -> 0.3048,
 * deg -> pi/180) and returns 0, or -1 when unknown.
 */
int units_factor(enum unit_kind kind, const char *unit, double *factor);

/* As units_factor(), but the spelling must match exactly (WITSML uom symbols
   are case-sensitive: "M" is refused, not read as metres). */
int units_factor_exact(enum unit_kind kind, const char *unit, double *factor);

/* The kind a unit name belongs to (first match), or UNIT_NONE when unknown. */
enum unit_kind units_kind_of(const char *unit);

/* Comma-separated list of the units accepted for kind, e.g. "m, mm, ft, in". */
const char *units_accepted(enum unit_kind kind);

/* Convert an SI value to the named unit (any kind); NaN when the unit is unknown. */
double units_from_si(double si, const char *unit);

/* Convert a value in the named unit (any kind) to SI; NaN when the unit is unknown. */
double units_to_si(double value, const char *unit);

/*
 * The unit that tables print for kind in a unit system, e.g. UNIT_LENGTH ->
 * "m" or "ft", UNIT_ANGLE -> "deg" in both, UNIT_CURVATURE -> "deg/30m" or
 * "deg/100ft", UNIT_LINEAR_MASS -> "kg/m" or "ppf".  Never NULL ("" for
 * UNIT_NONE).  The string is static.
 */
const char *units_name(enum unit_kind kind, enum unit_system sys);

/* An SI value converted to the display unit units_name(kind, sys). */
double units_display(double si, enum unit_kind kind, enum unit_system sys);

/*
 * Format an SI value in the display unit of kind with prec digits after the
 * point, e.g. "740.5 m" or "2429.5 ft"; a non-finite value (a quantity the
 * input did not give) prints as "(not given)".  Returns buf.
 */
char *units_format(char *buf, size_t n, double si, enum unit_kind kind, enum unit_system sys,
                   int prec);

#endif
