/* Quantities with units: parsing into SI and converting back for display. */
#include "units.h"

#include <ctype.h>
#include <stdarg.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "angle.h"

/* Exact definitions (NIST SP 811): international foot, pound, pound-force, US gallon. */
#define FT 0.3048
#define INCH 0.0254
#define LBM 0.45359237
#define LBF 4.4482216152605
#define USGAL 3.785411784e-3
#define PSI (LBF / (INCH * INCH))

struct unit_def {
    enum unit_kind kind;
    const char *name;
    double factor; /* SI per unit */
};

/* Every accepted unit; the first entry of a kind is its SI unit. */
static const struct unit_def unit_defs[] = {
    {UNIT_LENGTH, "m", 1.0},
    {UNIT_LENGTH, "mm", 1e-3},
    {UNIT_LENGTH, "cm", 1e-2},
    {UNIT_LENGTH, "km", 1e3},
    {UNIT_LENGTH, "ft", FT},
    {UNIT_LENGTH, "in", INCH},
    {UNIT_ANGLE, "rad", 1.0},
    {UNIT_ANGLE, "deg", ANGLE_PI / 180.0},
    {UNIT_MASS, "kg", 1.0},
    {UNIT_MASS, "g", 1e-3},
    {UNIT_MASS, "t", 1e3},
    {UNIT_MASS, "lbm", LBM},
    {UNIT_MASS, "lb", LBM},
    {UNIT_LINEAR_MASS, "kg/m", 1.0},
    {UNIT_LINEAR_MASS, "ppf", LBM / FT}, /* 1.48816394 kg/m */
    {UNIT_LINEAR_MASS, "lb/ft", LBM / FT},
    {UNIT_LINEAR_MASS, "lbm/ft", LBM / FT},
    {UNIT_DENSITY, "kg/m3", 1.0},
    {UNIT_DENSITY, "kg/m^3", 1.0},
    {UNIT_DENSITY, "g/cm3", 1e3},
    {UNIT_DENSITY, "g/cm^3", 1e3},
    {UNIT_DENSITY, "sg", 1e3},
    {UNIT_DENSITY, "ppg", LBM / USGAL}, /* 119.826 kg/m3 */
    {UNIT_DENSITY, "lb/gal", LBM / USGAL},
    {UNIT_PRESSURE, "Pa", 1.0},
    {UNIT_PRESSURE, "kPa", 1e3},
    {UNIT_PRESSURE, "MPa", 1e6},
    {UNIT_PRESSURE, "GPa", 1e9},
    {UNIT_PRESSURE, "bar", 1e5},
    {UNIT_PRESSURE, "psi", PSI},
    {UNIT_VELOCITY, "m/s", 1.0},
    {UNIT_VELOCITY, "mm/s", 1e-3},
    {UNIT_VELOCITY, "m/min", 1.0 / 60.0},
    {UNIT_VELOCITY, "m/h", 1.0 / 3600.0},
    {UNIT_VELOCITY, "ft/s", FT},
    {UNIT_VELOCITY, "ft/min", FT / 60.0},
    {UNIT_ACCEL, "m/s^2", 1.0},
    {UNIT_ACCEL, "m/s2", 1.0},
    {UNIT_ACCEL, "mm/s^2", 1e-3},
    {UNIT_ACCEL, "ft/s^2", FT},
    {UNIT_ACCEL, "ft/s2", FT},
    {UNIT_FORCE, "N", 1.0},
    {UNIT_FORCE, "kN", 1e3},
    {UNIT_FORCE, "daN", 10.0},
    {UNIT_FORCE, "lbf", LBF},
    {UNIT_FORCE, "klbf", 1e3 * LBF},
    {UNIT_STIFFNESS, "N/m", 1.0},
    {UNIT_STIFFNESS, "kN/m", 1e3},
    {UNIT_STIFFNESS, "N/mm", 1e3},
    {UNIT_STIFFNESS, "lbf/in", LBF / INCH},
    {UNIT_DAMPING, "N*s/m", 1.0},
    {UNIT_DAMPING, "Ns/m", 1.0},
    {UNIT_DAMPING, "N.s/m", 1.0},
    {UNIT_DAMPING, "kN*s/m", 1e3},
    {UNIT_DAMPING, "lbf*s/in", LBF / INCH},
    {UNIT_TIME, "s", 1.0},
    {UNIT_TIME, "ms", 1e-3},
    {UNIT_TIME, "min", 60.0},
    {UNIT_TIME, "h", 3600.0},
    {UNIT_AREA, "m2", 1.0},
    {UNIT_AREA, "m^2", 1.0},
    {UNIT_AREA, "cm2", 1e-4},
    {UNIT_AREA, "cm^2", 1e-4},
    {UNIT_AREA, "mm2", 1e-6},
    {UNIT_AREA, "mm^2", 1e-6},
    {UNIT_AREA, "in2", INCH *INCH},
    {UNIT_AREA, "in^2", INCH *INCH},
    {UNIT_FORCE_PER_LENGTH, "N/m", 1.0},
    {UNIT_FORCE_PER_LENGTH, "kN/m", 1e3},
    {UNIT_FORCE_PER_LENGTH, "lbf/ft", LBF / FT},
    {UNIT_CURVATURE, "rad/m", 1.0},
    {UNIT_CURVATURE, "1/m", 1.0},
    {UNIT_CURVATURE, "deg/m", ANGLE_PI / 180.0},
    {UNIT_CURVATURE, "deg/30m", ANGLE_PI / 180.0 / 30.0},
    {UNIT_CURVATURE, "deg/100ft", ANGLE_PI / 180.0 / (100.0 * FT)},
    {UNIT_SECOND_MOMENT, "m4", 1.0},
    {UNIT_SECOND_MOMENT, "m^4", 1.0},
    {UNIT_SECOND_MOMENT, "cm4", 1e-8},
    {UNIT_SECOND_MOMENT, "cm^4", 1e-8},
    {UNIT_SECOND_MOMENT, "mm4", 1e-12},
    {UNIT_SECOND_MOMENT, "mm^4", 1e-12},
    {UNIT_SECOND_MOMENT, "in4", INCH *INCH *INCH *INCH},
    {UNIT_SECOND_MOMENT, "in^4", INCH *INCH *INCH *INCH},
    {UNIT_FREQUENCY, "Hz", 1.0},
    {UNIT_FREQUENCY, "1/s", 1.0},
};
#define NDEFS (sizeof unit_defs / sizeof unit_defs[0])

/* Names of the kinds, for messages. */
static const char *const kind_names[UNIT_KIND_COUNT] = {
    "dimensionless",
    "length",
    "angle",
    "mass",
    "mass per length",
    "density",
    "pressure",
    "velocity",
    "acceleration",
    "force",
    "stiffness",
    "damping",
    "time",
    "area",
    "force per length",
    "curvature",
    "second moment of area",
    "frequency",
};

/* Display units: [kind][UNITS_SI, UNITS_FIELD]. */
static const char *const display_names[UNIT_KIND_COUNT][2] = {
    {"", ""},
    {"m", "ft"},
    {"deg", "deg"},
    {"kg", "lbm"},
    {"kg/m", "ppf"},
    {"kg/m3", "ppg"},
    {"Pa", "psi"},
    {"m/s", "ft/s"},
    {"m/s^2", "ft/s^2"},
    {"N", "lbf"},
    {"N/m", "lbf/in"},
    {"N*s/m", "lbf*s/in"},
    {"s", "s"},
    {"m2", "in2"},
    {"N/m", "lbf/ft"},
    {"deg/30m", "deg/100ft"},
    {"m4", "in4"},
    {"Hz", "Hz"},
};

/* Find a unit of kind (UNIT_KIND_COUNT = any kind): exact spelling first, then ignoring case. */
static const struct unit_def *find_def(enum unit_kind kind, const char *name)
{
    const struct unit_def *hit = NULL;
    size_t i;
    int nhit = 0;

    for (i = 0; i < NDEFS; i++)
        if ((kind == UNIT_KIND_COUNT || unit_defs[i].kind == kind) &&
            strcmp(unit_defs[i].name, name) == 0)
            return &unit_defs[i];
    for (i = 0; i < NDEFS; i++)
        if ((kind == UNIT_KIND_COUNT || unit_defs[i].kind == kind) &&
            strcasecmp(unit_defs[i].name, name) == 0) {
            if (hit == NULL || hit->factor != unit_defs[i].factor)
                nhit++;
            if (hit == NULL)
                hit = &unit_defs[i];
        }
    return nhit == 1 ? hit : NULL;
}

int units_factor(enum unit_kind kind, const char *unit, double *factor)
{
    const struct unit_def *u;

    if (unit == NULL || kind <= UNIT_NONE || kind >= UNIT_KIND_COUNT)
        return -1;
    u = find_def(kind, unit);
    if (u == NULL)
        return -1;
    *factor = u->factor;
    return 0;
}

int units_factor_exact(enum unit_kind kind, const char *unit, double *factor)
{
    size_t i;

    if (unit == NULL || kind <= UNIT_NONE || kind >= UNIT_KIND_COUNT)
        return -1;
    for (i = 0; i < NDEFS; i++)
        if (unit_defs[i].kind == kind && strcmp(unit_defs[i].name, unit) == 0) {
            *factor = unit_defs[i].factor;
            return 0;
        }
    return -1;
}

enum unit_kind units_kind_of(const char *unit)
{
    const struct unit_def *u = unit ? find_def(UNIT_KIND_COUNT, unit) : NULL;

    return u ? u->kind : UNIT_NONE;
}

const char *units_accepted(enum unit_kind kind)
{
    static char lists[UNIT_KIND_COUNT][256];
    char *buf;
    size_t i, len = 0;

    if (kind <= UNIT_NONE || kind >= UNIT_KIND_COUNT)
        return "none (a bare number)";
    buf = lists[kind];
    if (buf[0] != '\0')
        return buf;
    for (i = 0; i < NDEFS; i++) {
        if (unit_defs[i].kind != kind)
            continue;
        len += (size_t)snprintf(buf + len, sizeof lists[kind] - len, "%s%s", len ? ", " : "",
                                unit_defs[i].name);
        if (len >= sizeof lists[kind])
            break;
    }
    return buf;
}

double units_from_si(double si, const char *unit)
{
    const struct unit_def *u = unit ? find_def(UNIT_KIND_COUNT, unit) : NULL;

    return u ? si / u->factor : NAN;
}

double units_to_si(double value, const char *unit)
{
    const struct unit_def *u = unit ? find_def(UNIT_KIND_COUNT, unit) : NULL;

    return u ? value * u->factor : NAN;
}

const char *units_name(enum unit_kind kind, enum unit_system sys)
{
    if (kind < 0 || kind >= UNIT_KIND_COUNT)
        return "";
    return display_names[kind][sys == UNITS_FIELD];
}

double units_display(double si, enum unit_kind kind, enum unit_system sys)
{
    double f;

    if (kind == UNIT_NONE || units_factor(kind, units_name(kind, sys), &f) != 0)
        return si;
    return si / f;
}

char *units_format(char *buf, size_t n, double si, enum unit_kind kind, enum unit_system sys,
                   int prec)
{
    const char *u = units_name(kind, sys);

    /* A quantity the input did not give (NaN) prints as such, never as "nan m". */
    if (!isfinite(si)) {
        snprintf(buf, n, "%s", "(not given)");
        return buf;
    }
    snprintf(buf, n, "%.*f%s%s", prec, units_display(si, kind, sys), u[0] ? " " : "", u);
    return buf;
}

/* Length of the number at the start of s (sign, digits, point, exponent); 0 if none. */
static size_t scan_number(const char *s)
{
    size_t i = 0, digits = 0;

    if (s[i] == '+' || s[i] == '-')
        i++;
    while (isdigit((unsigned char)s[i]))
        i++, digits++;
    if (s[i] == '.') {
        i++;
        while (isdigit((unsigned char)s[i]))
            i++, digits++;
    }
    if (digits == 0)
        return 0;
    if (s[i] == 'e' || s[i] == 'E') {
        size_t j = i + 1;
        if (s[j] == '+' || s[j] == '-')
            j++;
        if (isdigit((unsigned char)s[j])) {
            while (isdigit((unsigned char)s[j]))
                j++;
            i = j;
        }
    }
    return i;
}

/* Write a message to err and the column to *errcol; returns -1. */
static int fail(char *err, size_t errlen, int *errcol, int col, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static int fail(char *err, size_t errlen, int *errcol, int col, const char *fmt, ...)
{
    va_list ap;

    if (err != NULL && errlen > 0) {
        va_start(ap, fmt);
        vsnprintf(err, errlen, fmt, ap);
        va_end(ap);
    }
    if (errcol != NULL)
        *errcol = col;
    return -1;
}

int units_parse_in(const char *text, enum unit_kind kind, const char *default_unit, double *si,
                   char *err, size_t errlen, int *errcol)
{
    char num[64], unit[64];
    const char *p, *q;
    size_t len, ulen = 0;
    double v, factor = 1.0;

    if (text == NULL)
        text = "";
    if (kind < UNIT_NONE || kind >= UNIT_KIND_COUNT)
        return fail(err, errlen, errcol, 1, "internal error: bad unit kind");
    p = text;
    while (isspace((unsigned char)*p))
        p++;
    if (*p == '\0')
        return fail(err, errlen, errcol, 1, "expected a %s, got '%s'",
                    kind == UNIT_NONE ? "number" : "quantity", text);
    len = scan_number(p);
    if (len == 0) {
        if (strncasecmp(p, "nan", 3) == 0 || strncasecmp(p, "inf", 3) == 0 ||
            strncasecmp(p + (*p == '-' || *p == '+'), "inf", 3) == 0)
            return fail(err, errlen, errcol, (int)(p - text) + 1, "'%s' is not a finite number",
                        text);
        return fail(err, errlen, errcol, (int)(p - text) + 1, "'%s' is not a number", text);
    }
    if ((p[len] == 'x' || p[len] == 'X') && len == 1 && p[0] == '0')
        return fail(err, errlen, errcol, (int)(p - text) + 1, "'%s' is not a decimal number", text);
    /* strtod on the scanned span only (a long mantissa is fine: 70 digits is 1e69). */
    errno = 0;
    if (len < sizeof num) {
        memcpy(num, p, len);
        num[len] = '\0';
        v = strtod(num, NULL);
    } else {
        char *big = malloc(len + 1);
        if (big == NULL)
            return fail(err, errlen, errcol, (int)(p - text) + 1, "out of memory");
        memcpy(big, p, len);
        big[len] = '\0';
        v = strtod(big, NULL);
        free(big);
    }
    if (!isfinite(v) || (errno == ERANGE && fabs(v) > 1.0))
        return fail(err, errlen, errcol, (int)(p - text) + 1, "'%s' is out of range", text);
    /* The unit: the rest, with spaces removed ("deg / 30 m" = "deg/30m"). */
    q = p + len;
    while (isspace((unsigned char)*q))
        q++;
    for (const char *r = q; *r; r++) {
        if (isspace((unsigned char)*r))
            continue;
        if (ulen + 1 >= sizeof unit)
            break;
        unit[ulen++] = *r;
    }
    unit[ulen] = '\0';
    if (ulen == 0) {
        if (default_unit != NULL && default_unit[0] != '\0' && kind != UNIT_NONE) {
            if (units_factor(kind, default_unit, &factor) != 0)
                return fail(err, errlen, errcol, 1, "unknown %s unit '%s' (accepted: %s)",
                            kind_names[kind], default_unit, units_accepted(kind));
        } else if (kind == UNIT_ANGLE) {
            factor = ANGLE_PI / 180.0; /* a bare angle is degrees */
        }
    } else if (kind == UNIT_NONE) {
        return fail(err, errlen, errcol, (int)(q - text) + 1,
                    "'%s' must be a bare number, without a unit", text);
    } else if (units_factor(kind, unit, &factor) != 0) {
        if (strcmp(unit, "%") != 0 && units_kind_of(unit) != UNIT_NONE)
            return fail(err, errlen, errcol, (int)(q - text) + 1,
                        "'%s' is a %s, expected a %s (accepted units: %s)", text,
                        kind_names[units_kind_of(unit)], kind_names[kind], units_accepted(kind));
        return fail(err, errlen, errcol, (int)(q - text) + 1,
                    "unknown %s unit '%s' in '%s' (accepted: %s)", kind_names[kind], q, text,
                    units_accepted(kind));
    }
    v *= factor;
    if (!isfinite(v))
        return fail(err, errlen, errcol, (int)(p - text) + 1, "'%s' is out of range", text);
    *si = v;
    return 0;
}

int units_parse(const char *text, enum unit_kind kind, double *si, char *err, size_t errlen,
                int *errcol)
{
    return units_parse_in(text, kind, NULL, si, err, errlen, errcol);
}

int units_check_range(double v, const char *text, enum unit_kind kind, double lo, double hi,
                      unsigned flags, const char *hint, char *err, size_t errlen)
{
    int open_lo = (flags & UNITS_OPEN_LO) != 0, open_hi = (flags & UNITS_OPEN_HI) != 0;
    const char *sep = hint ? "; " : "", *h = hint ? hint : "";
    const char *u = units_name(kind, UNITS_SI), *us = *u ? " " : "";
    /* the bounds as the SI display shows them (angles in degrees) */
    double dlo = units_display(lo, kind, UNITS_SI), dhi = units_display(hi, kind, UNITS_SI);

    if (open_hi && v >= hi)
        return fail(err, errlen, NULL, 0, "must be below %g%s%s, got '%s'%s%s", dhi, us, u, text,
                    sep, h);
    if (!(open_lo ? v <= lo : v < lo) && !(v > hi))
        return 0;
    if ((isinf(hi) || open_hi) && lo == 0)
        return fail(err, errlen, NULL, 0, "must be %s, got '%s'%s%s",
                    open_lo ? "positive" : "zero or positive", text, sep, h);
    if (isinf(hi) || open_hi)
        return fail(err, errlen, NULL, 0, "must be %s %g%s%s, got '%s'%s%s",
                    open_lo ? "greater than" : "at least", dlo, us, u, text, sep, h);
    return fail(err, errlen, NULL, 0, "must be between %g and %g%s%s, got '%s'%s%s", dlo, dhi, us, u,
                text, sep, h);
}

int units_parse_int(const char *text, long min, long max, long *out, char *err, size_t errlen)
{
    const char *p = text ? text : "";
    char *end;
    long v;

    while (*p == ' ')
        p++;
    /* strtol alone would take leading tabs/newlines and, in some C libraries, "0x" */
    if (!(isdigit((unsigned char)*p) ||
          ((*p == '-' || *p == '+') && isdigit((unsigned char)p[1]))))
        return fail(err, errlen, NULL, 0, "must be a whole number, got '%s'", text ? text : "");
    errno = 0;
    v = strtol(p, &end, 10);
    while (*end == ' ')
        end++;
    if (*end != '\0')
        return fail(err, errlen, NULL, 0, "must be a whole number, got '%s'", text);
    if (errno == ERANGE || v < min || v > max)
        return fail(err, errlen, NULL, 0, "must be between %ld and %ld, got '%s'", min, max, text);
    *out = v;
    return 0;
}
