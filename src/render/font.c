/* The fonts of every drawing (see font.h). */
#include "font.h"

void font_set(PangoLayout *l, double pt, int bold, int mono)
{
    PangoFontDescription *fd =
        pango_font_description_from_string(mono ? FONT_MONO : FONT_SANS);
    pango_font_description_set_absolute_size(fd, pt * PANGO_SCALE);
    if (bold)
        pango_font_description_set_weight(fd, PANGO_WEIGHT_BOLD);
    pango_layout_set_font_description(l, fd);
    pango_font_description_free(fd);
}
