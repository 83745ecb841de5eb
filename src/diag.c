/* Located diagnostics: recording and printing. */
#include "diag.h"

#include <stdarg.h>
#include <string.h>

void diag_clear(struct diag *d)
{
    memset(d, 0, sizeof *d);
}

int diag_set(struct diag *d, int status, const char *file, int line, int col, const char *fmt, ...)
{
    va_list ap;

    if (d == NULL)
        return -1;
    diag_clear(d);
    d->status = status;
    if (file != NULL)
        snprintf(d->file, sizeof d->file, "%s", file);
    d->line = line;
    d->col = col;
    va_start(ap, fmt);
    vsnprintf(d->msg, sizeof d->msg, fmt, ap);
    va_end(ap);
    return -1;
}

void diag_source(struct diag *d, const char *text, size_t len, int caret)
{
    size_t i, n = 0;

    if (d == NULL || text == NULL)
        return;
    /* Printable copy: tabs become spaces so the caret lines up. */
    for (i = 0; i < len && n + 1 < sizeof d->source; i++) {
        unsigned char c = (unsigned char)text[i];
        if (c == '\r' || c == '\n')
            break;
        d->source[n++] = (c == '\t' || c < 0x20) ? ' ' : (char)c;
    }
    d->source[n] = '\0';
    d->caret = caret;
}

/* Print the location prefix shared by errors and warnings. */
static void print_where(FILE *fp, const char *file, int line, int col)
{
    fputs("bendrig: ", fp);
    if (file != NULL && file[0] != '\0') {
        fputs(file, fp);
        if (line > 0) {
            fprintf(fp, ":%d", line);
            if (col > 0)
                fprintf(fp, ":%d", col);
        }
        fputs(": ", fp);
    }
}

void diag_print(const struct diag *d, FILE *fp)
{
    print_where(fp, d->file, d->line, d->col);
    fprintf(fp, "error: %s\n", d->msg);
    if (d->source[0] != '\0') {
        fprintf(fp, "%5d | %s\n", d->line, d->source);
        if (d->caret > 0)
            fprintf(fp, "      | %*s^\n", d->caret - 1, "");
    }
}

void diag_warn(const char *file, int line, int col, const char *fmt, ...)
{
    va_list ap;

    print_where(stderr, file, line, col);
    fputs("warning: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}
