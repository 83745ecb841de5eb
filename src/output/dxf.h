/*
 * The rig sheet's geometry as DXF R12 ASCII for the machine shop: the same
 * cairo-free geometry (layoutgeom.h) that the drawing uses, in millimetres
 * at 1:1 (real rig size), x to the right and y up (y = -depth), one layer
 * per part group.  Entities: LINE, ARC, CIRCLE, POLYLINE/VERTEX/SEQEND and
 * TEXT (group codes per the AutoCAD R12 DXF reference); no DXF library.
 */
#ifndef BENDRIG_DXF_H
#define BENDRIG_DXF_H

#include <stdio.h>

#include "diag.h"
#include "layoutgeom.h"

/* Millimetres per metre: DXF drawing units are mm ($INSUNITS 4). */
#define DXF_MM_PER_M 1000.0

/*
 * Write the DXF of in to path (NULL or "-" = stdout) atomically (out.h's
 * out_open/out_commit: no partial file).  Returns 0, or -1 with d set.
 */
int dxf_write(const char *path, const struct layout_input *in, struct diag *d);

#endif
