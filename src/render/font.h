/* The fonts of every drawing: the pager's, the rig sheet's and the charts'. */
#ifndef BENDRIG_FONT_H
#define BENDRIG_FONT_H

#include <pango/pangocairo.h>

#define FONT_SANS "DejaVu Sans"
#define FONT_MONO "DejaVu Sans Mono"

/* Set l's font to FONT_SANS (mono: FONT_MONO) at size pt (absolute: 1 pt = 1 user unit). */
void font_set(PangoLayout *l, double pt, int bold, int mono);

#endif
