/*
 * A recorded measurement file read as named channels: what the LabVIEW
 * readers (lvm.h, tdms.h) build and what `bendrig log` lists and the rig-log
 * mapping (riglog.h) picks from.  A channel has a group (TDMS; "" in an
 * LVM file), a unit as the file names it ("" when none), its samples, and
 * its timing: either explicit times x (an LVM X column) or a start t0 and
 * an interval dt (LVM X0 / Delta_X, TDMS wf_start_offset / wf_increment;
 * dt NAN when the file gives none).  Every string and array is owned by the
 * file; chanfile_free() frees it all.  Nothing here prints.
 */
#ifndef BENDRIG_CHANFILE_H
#define BENDRIG_CHANFILE_H

#include <stddef.h>

#include "diag.h"

/* Largest file read, in bytes. */
#define CHANFILE_MAX_BYTES (512UL * 1024 * 1024)
/* Most channels (and groups) one file may hold. */
#define CHANFILE_MAX_CHANNELS 4096
/* Most samples of all channels together (8 bytes each once read). */
#define CHANFILE_MAX_VALUES (32UL * 1024 * 1024)
/* Longest name, unit or property string kept, in bytes. */
#define CHANFILE_MAX_NAME 4096

struct chanfile_chan {
    char *name, *group, *unit; /* owned; unit "" when the file names none */
    size_t n, cap;             /* samples, allocated */
    size_t count;              /* samples present (values not NAN for an empty field) */
    double *y;                 /* n values; NAN for an empty field or a value not read */
    double *x;                 /* n times (s), or NULL: time = t0 + i dt */
    double t0, dt;             /* s; dt NAN when the file gives no timing */
    int numeric;               /* 0 when the values are not numbers (TDMS strings) */
};

struct chanfile {
    char file[4096];    /* name used in messages */
    const char *format; /* "lvm" or "tdms" */
    size_t ngroups;
    char **groups; /* owned, in file order (TDMS; none in LVM) */
    size_t nch;
    struct chanfile_chan *ch; /* owned, in file order */
    size_t nvalues;           /* samples of all channels, bounded by CHANFILE_MAX_VALUES */
};

/* A new empty file named name; NULL when out of memory. */
struct chanfile *chanfile_alloc(const char *name, const char *format);

/* Free f; NULL is a no-op. */
void chanfile_free(struct chanfile *f);

/* The channel named name in group (NULL or "": any group), or NULL. */
struct chanfile_chan *chanfile_find(const struct chanfile *f, const char *group, const char *name);

/* Add a group named name (len bytes) unless there; its index, or -1 (out of memory or too many). */
long chanfile_group(struct chanfile *f, const char *name, size_t len);

/* Add a channel (copies the strings); the new channel, or NULL (out of memory or too many). */
struct chanfile_chan *chanfile_add(struct chanfile *f, const char *group, const char *name,
                                   const char *unit);

/*
 * Make room for n more samples of ch (and of its times when with_x).
 * 0, 1 when the file would pass CHANFILE_MAX_VALUES, -1 out of memory.
 */
int chanfile_reserve(struct chanfile *f, struct chanfile_chan *ch, size_t n, int with_x);

/* Time (s) of sample i of ch: x[i], or t0 + i dt (NAN without timing). */
double chanfile_time(const struct chanfile_chan *ch, size_t i);

/* A copy of len bytes of s as a NUL-terminated string; NULL when out of memory. */
char *chanfile_strndup(const char *s, size_t len);

/* As chanfile_strndup(), but text that is not UTF-8 is taken as Latin-1 and converted. */
char *chanfile_text(const char *s, size_t len);

#endif
