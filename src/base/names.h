/* Names of enum values: the one "name -> index" lookup of every parser of a name list. */
#ifndef BENDRIG_NAMES_H
#define BENDRIG_NAMES_H

#include <stddef.h>

/* n for a NULL-terminated list. */
#define NAMES_ALL ((size_t)-1)

/* The index of s among the first n names (a NULL name ends the list), or -1. */
int names_index(const char *const *names, size_t n, const char *s);

/* 1 when the file name path ends in ext (".xml"), ignoring ASCII case, with something before it. */
int names_has_ext(const char *path, const char *ext);

#endif
