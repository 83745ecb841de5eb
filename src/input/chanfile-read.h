/* Reading a LabVIEW file: LVM (lvm.h) or TDMS (tdms.h), by its name's ending. */
#ifndef BENDRIG_CHANFILE_READ_H
#define BENDRIG_CHANFILE_READ_H

#include "chanfile.h"
#include "diag.h"

/*
 * Read path as an LVM (.lvm) or TDMS (.tdms) file by its name's ending
 * (case-insensitive).  Returns the file, or NULL with d set; 1 in *known
 * when the ending is one of these (0: not a LabVIEW file, d not set).
 */
struct chanfile *chanfile_read(const char *path, int *known, struct diag *d);

/* 1 when path ends in .lvm or .tdms (case-insensitive). */
int chanfile_is_labview(const char *path);

#endif
