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
/* Widest part of a source line quoted in a diagnostic, in bytes. */
#define DIAG_SOURCE_WIDTH 160

struct diag {
    int status;
    char file[4096];
    int line, col;
    int caret;
    char msg[5120]; /* room for a message quoting a whole path */
    char source[DIAG_SOURCE_WIDTH + 8]; /* the quoted window, "..." at a cut end */
};

/* Clear d to "no error". */
void diag_clear(struct diag *d);

/* Record an error (printf-style message, lowercase, no full stop); returns -1. */
int diag_set(struct diag *d, int status, const char *file, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));

/* Attach the offending source line (len bytes of text; stops at a newline); a
   line wider than DIAG_SOURCE_WIDTH is cut to a window around the caret. */
void diag_source(struct diag *d, const char *text, size_t len, int caret);

/* Print "bendrig: FILE:LINE:COL: error: MSG", then the source line if any. */
void diag_print(const struct diag *d, FILE *fp);

/* Print "bendrig: [FILE:LINE:COL: ]warning: MSG" to stderr (command layer only). */
void diag_warn(const char *file, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif
