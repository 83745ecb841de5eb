/* Located diagnostics and the program's exit statuses. */
#ifndef BENDRIG_DIAG_H
#define BENDRIG_DIAG_H

#include <stdio.h>

/* Exit statuses of the program; library code returns them in struct diag. */
enum exit_status {
    EXIT_OK = 0,
    EXIT_CHECK_FAILED = 1, /* a design check failed */
    EXIT_USAGE = 2,        /* bad command line */
    EXIT_BAD_INPUT = 3,    /* a file could not be read or is invalid */
    EXIT_SYSTEM = 4,       /* cannot write, out of memory, I/O error */
};

/*
 * One error, with where it was found.  Readers fill it and return -1; only
 * the command layer prints it.  line and col are 1-based, 0 when unknown.
 * For delimited files col is the field number; caret is the 1-based
 * character position in source to mark (0 = no caret).
 */
struct diag {
    int status;
    char file[512];
    int line, col;
    int caret;
    char msg[1024];
    char source[512];
};

/* Clear d to "no error". */
void diag_clear(struct diag *d);

/* Record an error (printf-style message, lowercase, no full stop); returns -1. */
int diag_set(struct diag *d, int status, const char *file, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));

/* Attach the offending source line (len bytes of text, newline excluded). */
void diag_source(struct diag *d, const char *text, size_t len, int caret);

/* Print "bendrig: FILE:LINE:COL: error: MSG", then the source line if any. */
void diag_print(const struct diag *d, FILE *fp);

/* Print "bendrig: [FILE:LINE:COL: ]warning: MSG" to stderr (command layer only). */
void diag_warn(const char *file, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif
