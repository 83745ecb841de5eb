/* Reading a LabVIEW file of either format (see chanfile-read.h). */
#include "chanfile-read.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "infile.h"
#include "lvm.h"
#include "tdms.h"

/* 1 when path ends in ext (case-insensitive). */
static int ends_with(const char *path, const char *ext)
{
    size_t n = strlen(path), m = strlen(ext);
    return n > m && strcasecmp(path + n - m, ext) == 0;
}

int chanfile_is_labview(const char *path)
{
    return ends_with(path, ".lvm") || ends_with(path, ".tdms");
}

struct chanfile *chanfile_read(const char *path, int *known, struct diag *d)
{
    char *buf;
    size_t len;
    struct chanfile *f;
    int lvm = ends_with(path, ".lvm");

    *known = chanfile_is_labview(path);
    if (!*known)
        return NULL;
    if (infile_read(path, CHANFILE_MAX_BYTES, &buf, &len, d) < 0)
        return NULL;
    f = lvm ? lvm_parse(buf, len, path, d) : tdms_parse((const unsigned char *)buf, len, path, d);
    free(buf);
    return f;
}
