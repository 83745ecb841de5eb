/*
 * TDMS files (.tdms), NI's binary format ("The NI TDMS File Format",
 * TDMS file format internal structure, versions 4712 and 4713).  A file is
 * a run of segments; each has a 28-byte lead-in
 *
 *     "TDSm"  u32 ToC mask  u32 version  u64 next segment offset  u64 raw data offset
 *
 * (offsets from the end of the lead-in; 0xFFFFFFFFFFFFFFFF = the last
 * segment, written by a program that stopped: read to the end of the
 * file), then, when the ToC says so (kTocMetaData, bit 1), the metadata: a
 * count of objects, each with a path ("/", "/'group'", "/'group'/'channel'",
 * ' doubled inside a name), a raw data index (0xFFFFFFFF: no data in this
 * segment; 0: as in the previous segment; else its length, the data type,
 * the dimension 1, the number of values and, for strings, their total size)
 * and properties (name, type, value).  Without kTocNewObjList (bit 2) the
 * segment's objects are the previous segment's, with those listed changed
 * or appended (incremental metadata); without kTocMetaData they are the
 * previous segment's unchanged.  The raw data (kTocRawData, bit 3) is a
 * number of equal chunks; a chunk holds each channel's values one channel
 * after another, or one value of each channel in turn when
 * kTocInterleavedData (bit 5) is set; kTocBigEndian (bit 6) makes the
 * numbers big-endian.  DAQmx raw data (kTocDAQmxRawData, bit 7, or the
 * DAQmx raw data indexes) is refused with a message.  Channel properties
 * read: wf_increment (s, the sample interval), wf_start_offset (s, the
 * first sample's time) and unit_string.  Numbers, booleans and time stamps
 * (seconds since 1904) are read as values; strings are counted, not read.
 * Every length and count is checked against the bytes that remain and the
 * bounds of chanfile.h before anything is allocated; errors name the byte
 * offset ("at byte N (segment K): ...").
 */
#ifndef BENDRIG_TDMS_H
#define BENDRIG_TDMS_H

#include <stddef.h>

#include "chanfile.h"

/* Parse len bytes of buf (a .tdms file named name).  The file, or NULL with d set. */
struct chanfile *tdms_parse(const unsigned char *buf, size_t len, const char *name,
                            struct diag *d);

#endif
