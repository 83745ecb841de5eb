/* Names of enum values (names.h). */
#include "names.h"

#include <string.h>
#include <strings.h>

int names_index(const char *const *names, size_t n, const char *s)
{
    size_t i;

    for (i = 0; i < n && names[i] != NULL; i++)
        if (strcmp(names[i], s) == 0)
            return (int)i;
    return -1;
}

int names_has_ext(const char *path, const char *ext)
{
    size_t n = strlen(path), e = strlen(ext);

    return n > e && strcasecmp(path + n - e, ext) == 0;
}
