/*
 * What a planar rig loses: the field string's 3D soft-string
 * pull-out force through the section against the same model over the 2D
 * profile the lab pipe is bent to, from the same tension at the section's
 * lower end (the string below is the field's either way).  The geometric
 * measures (lateral offset from the best-fitting vertical plane, total
 * dogleg against the profile's bending) are in struct profile.
 * SI throughout; nothing here prints or reads files.
 */
#ifndef BENDRIG_PLANAR_H
#define BENDRIG_PLANAR_H

#include "diag.h"

struct design;
struct pipe;
struct profile;

struct planar_forces {
    double lower;    /* N: tension at the section's lower end (3D well, pulling out) */
    double force_3d; /* N: tension at the section top, 3D soft-string (Johancsik) */
    double force_2d; /* N: the same over the 2D profile, from the same lower tension */
    double gap;      /* force_2d / force_3d - 1 (negative: the planar rig reads less) */
};

/*
 * The forces above for pipe (NULL = the design's field string) over the
 * design's section, flattened as in profile p (which must cover the
 * design's section).  Returns 0, or -1 with d set.
 */
int planar_forces(const struct design *des, const struct pipe *pipe, const struct profile *p,
                  struct planar_forces *out, struct diag *d);

#endif
