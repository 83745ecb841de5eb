/*
 * WITSML 1.4.1.1 trajectory objects read through expat: the md, incl and azi
 * of every trajectoryStation with their uom attributes (lengths m, mm, cm,
 * km, ft, in; angles dega, rad), and tvd, dispNs, dispEw where present (the
 * first station's are the tie-in).  A file holding several trajectory
 * objects needs survey_opts.trajectory (a uid or a name).  A DTD, an entity
 * declaration, elements nested deeper than WITSML_MAX_DEPTH and values
 * longer than WITSML_MAX_VALUE are rejected; expat never reads the network
 * or other files.  Every error is located (file:line:col from the parser).
 */
#ifndef BENDRIG_WITSML_H
#define BENDRIG_WITSML_H

#include <stddef.h>

#include "diag.h"
#include "survey.h"

/* Deepest element nesting accepted (a trajectory station is at depth 4). */
#define WITSML_MAX_DEPTH 32
/* Longest text value of one element, bytes. */
#define WITSML_MAX_VALUE 256
/* Largest file witsml_read() accepts, bytes. */
#define WITSML_MAX_BYTES (256u * 1024u * 1024u)

/* Read a WITSML file; a survey the caller frees, or NULL with d set. */
struct survey *witsml_read(const char *path, const struct survey_opts *opt, struct diag *d);

/* As witsml_read(), from len bytes of buf; name is used in messages. */
struct survey *witsml_parse(const char *buf, size_t len, const char *name,
                            const struct survey_opts *opt, struct diag *d);

#endif
