/*
 * The design report: a multi-page A4 PDF a supervisor can review without
 * the spreadsheet (summary, field trajectory, lab profile with the chain,
 * the Appendix D sizing tables, static forces of every drag model, checks,
 * similarity and bill of materials, the simulated hookload, and the survey
 * appendix).
 *
 * The job (job.h) computes every result; report_write() only draws them.
 * report_layout() turns the same results into the input of the rig drawing
 * (layout.h).
 */
#ifndef BENDRIG_REPORT_H
#define BENDRIG_REPORT_H

#include <stddef.h>

#include "diag.h"
#include "layout.h"

struct job;

/* Fill the rig drawing's input from rd's recommended pair (pointers into rd stay valid). */
void report_layout(const struct job *rd, struct layout_input *li);

/*
 * The section's 2D profile as the report draws it (the flattening the design
 * uses): for each of rd's profile points the departure from the section top
 * along the profile (m) into dep and the TVD (m) into tvd, each with room for
 * rd->prof->n values.  Returns the count (0 without a profile).
 */
size_t report_section_profile(const struct job *rd, double *dep, double *tvd);

/* The full survey goes beside the report: NAME.pdf -> NAME-survey.csv. */
#define REPORT_SURVEY_SUFFIX "-survey.csv"

/*
 * Write the report PDF to path atomically, and for a full design the whole
 * survey with its trajectory to NAME-survey.csv beside it (the PDF's
 * appendix lists only the section's stations).  Returns 0, or -1 with d set
 * and neither file left.
 */
int report_write(const char *path, const struct job *rd, struct diag *d);

#endif
