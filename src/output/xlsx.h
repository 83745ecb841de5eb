/*
 * The live spreadsheet: the sizing of thesis Appendix D as an
 * Excel workbook (libxlsxwriter), laid out like the thesis's sheet.
 *
 * Sheet "sizing": the inputs in cells (blue), one column per candidate
 * pipe, a units column, and every derived row a formula whose value is
 * cached as bendrig computed it, so a spreadsheet shows the numbers at once
 * and recalculates them when an input is edited.  The field forces follow
 * an edit only where the run's drag model has a closed form per row: the
 * string below the section as straight intervals and kinks (chord or
 * soft-string), and the section itself under the chord model (thesis eq.
 * 31, one interval at its mean inclination).  Otherwise (soft-string or
 * discrete through the curved section, a curved well below, a stiff pipe)
 * the force is bendrig's value in grey, which does not follow an edit; the
 * chord formula beside it does.  Sheet "equivalent lengths": lab length *
 * w_i / w_j as formulas.  Sheet "checks": the verdicts and their numbers
 * as values.  Always SI units.
 */
#ifndef BENDRIG_XLSX_H
#define BENDRIG_XLSX_H

#include "diag.h"

struct job;

/*
 * Write the workbook of j's sizing (j->size with the drag model
 * j->opts.model; j->check when the job computed it, else the checks are
 * run here) to path atomically (out.h: a temporary file renamed into place,
 * none left on failure).  path must be a file: NULL, "-" (standard output),
 * a device or a FIFO are refused, since the workbook is a zip archive that
 * is written by name.  Returns 0, or -1 with d set.
 */
int xlsx_write_size(const char *path, const struct job *j, struct diag *d);

#endif
