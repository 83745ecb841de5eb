/*
 * LabVIEW Measurement files (.lvm), the text format National Instruments
 * documents ("Specification for the LabVIEW Measurement File", LVM 1 and 2):
 *
 *     LabVIEW Measurement
 *     Writer_Version  2          file header: tag TAB value
 *     Separator       Tab        Tab or Comma: the field separator
 *     Decimal_Separator  .       . or , (LVM 2; LVM 1 is always .)
 *     X_Columns       One        No, One (one X column) or Multi (one per channel)
 *     ***End_of_Header***
 *
 *     Channels        2          segment header: one value per data column
 *     Samples         100  100
 *     Y_Unit_Label    Volts  mm
 *     X0              0  0       start time of each channel (s)
 *     Delta_X         0.001  0.001
 *     ***End_of_Header***
 *     X_Value  Load Cell  Encoder  Comment
 *     0.000    1.2        0.0
 *
 * A segment header's values sit in the columns of their channels (in a
 * Multi file the X columns leave gaps), so channel k's value is the field
 * of its data column.  Several segments follow one another, each with its
 * own header; a channel of the same name in a later segment continues.  An
 * empty field is no sample (NAN in the channel, not counted); the Comment
 * column is text and skipped; special blocks (***Start_Special*** to
 * ***End_Special***) are skipped.  Each sample's time is its X value, or
 * X0 + k Delta_X of its segment when the file has no X column.  Errors are
 * "FILE:LINE:FIELD: error: ..." with the line quoted.
 */
#ifndef BENDRIG_LVM_H
#define BENDRIG_LVM_H

#include <stddef.h>

#include "chanfile.h"

/* Parse len bytes of buf (an .lvm file named name).  The file, or NULL with d set. */
struct chanfile *lvm_parse(const char *buf, size_t len, const char *name, struct diag *d);

#endif
