/*
 * pi and degree <-> radian conversion: the one definition for the whole
 * program (M_PI is not in strict C11).  Angles are radians inside; degrees
 * exist only at the edges (reading, printing).
 */
#ifndef BENDRIG_ANGLE_H
#define BENDRIG_ANGLE_H

#define ANGLE_PI 3.14159265358979323846
/* Radians in one degree, and degrees in one radian. */
#define ANGLE_RAD_PER_DEG (ANGLE_PI / 180.0)
#define ANGLE_DEG_PER_RAD (180.0 / ANGLE_PI)

#endif
