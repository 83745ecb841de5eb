/* The invariants survey.h promises, checked by the survey fuzz targets. */
#ifndef BENDRIG_FUZZ_SURVEY_CHECK_H
#define BENDRIG_FUZZ_SURVEY_CHECK_H

#include <math.h>
#include <stdlib.h>

#include "angle.h"
#include "survey.h"

/* Abort unless s has n >= 2, MD increasing, angles in range and a finite tie-in. */
static void check_survey(const struct survey *s)
{
    size_t i;

    if (s->n < 2 || (s->has_tie && !isfinite(s->tie_tvd)))
        abort();
    for (i = 0; i < s->n; i++) {
        if (!isfinite(s->md[i]) || s->md[i] < 0 || (i > 0 && !(s->md[i] > s->md[i - 1])))
            abort();
        if (!(s->inc[i] >= 0 && s->inc[i] <= ANGLE_PI) ||
            !(s->azi[i] >= 0 && s->azi[i] <= 2 * ANGLE_PI))
            abort();
    }
}

#endif
