/*
 * `bendrig simulate DESIGN --compare LOG` (issue 8): simulate the chain
 * driven by the log's measured block position and print how the simulated
 * loads compare with the measured ones (RMS, bias, largest error, peaks),
 * as a table, CSV or JSON.  The command layer's side of fit_compare_run().
 */
#ifndef BENDRIG_COMPARE_H
#define BENDRIG_COMPARE_H

#include "chain.h"
#include "cmd.h"

/*
 * Read log_path, run c against it (fit_compare_run) and write the
 * comparison to o->output in o->format / o->units; prints warnings (gaps)
 * and errors itself.  Returns the exit status.
 */
int compare_command(const struct chain *c, const char *log_path, const struct cmd_opts *o);

#endif
