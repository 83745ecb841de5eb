/* Reading a LabVIEW file of either format (see chanfile-read.h). */
#include "chanfile-read.h"

#include <stdlib.h>
#include <string.h>

#include "infile.h"
#include "lvm.h"
#include "names.h"
#include "tdms.h"

int chanfile_is_labview(const char *path)
{
    return names_has_ext(path, ".lvm") || names_has_ext(path, ".tdms");
}

struct chanfile *chanfile_read(const char *path, int *known, struct diag *d)
{
    char *buf;
    size_t len;
    struct chanfile *f;
    int lvm = names_has_ext(path, ".lvm");

    *known = chanfile_is_labview(path);
    if (!*known)
        return NULL;
    if (infile_read(path, CHANFILE_MAX_BYTES, &buf, &len, d) < 0)
        return NULL;
    f = lvm ? lvm_parse(buf, len, path, d) : tdms_parse((const unsigned char *)buf, len, path, d);
    free(buf);
    return f;
}
