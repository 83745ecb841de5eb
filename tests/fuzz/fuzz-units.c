/*
 * libFuzzer target for the unit parser: the first byte picks a unit kind
 * (and whether a default unit is used), the rest is the text given to
 * units_parse() / units_parse_in().  A success must give a finite value; a
 * failure must give a message and a column inside the text (or 1).
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"

/* Longest text tried (units_parse takes NUL-terminated text). */
#define FUZZ_MAX_TEXT 4096

/* Default units tried with units_parse_in(), one per fuzz input. */
static const char *const defaults[] = {NULL, "ft", "m", "deg", "in", "psi", "bogus"};

/* One fuzz input. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char text[FUZZ_MAX_TEXT + 1];
    char err[512];
    enum unit_kind kind;
    const char *def;
    double v = 0, f;
    int col = 0, rc;
    size_t n;

    if (size < 1 || size - 1 > FUZZ_MAX_TEXT)
        return 0;
    kind = (enum unit_kind)(data[0] % UNIT_KIND_COUNT);
    def = defaults[(data[0] / UNIT_KIND_COUNT) % (sizeof defaults / sizeof defaults[0])];
    n = size - 1;
    memcpy(text, data + 1, n);
    text[n] = '\0';

    err[0] = '\0';
    rc = units_parse(text, kind, &v, err, sizeof err, &col);
    if (rc == 0 && !isfinite(v))
        abort();
    if (rc != 0 && (err[0] == '\0' || col < 1 || (size_t)col > strlen(text) + 1))
        abort();

    err[0] = '\0';
    rc = units_parse_in(text, kind, def, &v, err, sizeof err, &col);
    if (rc == 0 && !isfinite(v))
        abort();
    if (rc != 0 && err[0] == '\0')
        abort();

    /* The text as a unit name: lookups must not crash and must agree. */
    if (units_factor(kind, text, &f) == 0 && !(isfinite(f) && f > 0))
        abort();
    (void)units_kind_of(text);
    (void)units_from_si(1.0, text);
    (void)units_to_si(1.0, text);
    return 0;
}
