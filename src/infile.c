/* Reading a whole input file: regular files only, never blocking, bounded. */
#include "infile.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* What kind of non-regular file st is, for the message. */
static const char *kind(const struct stat *st)
{
    if (S_ISFIFO(st->st_mode))
        return "a FIFO";
    if (S_ISCHR(st->st_mode) || S_ISBLK(st->st_mode))
        return "a device";
    if (S_ISSOCK(st->st_mode))
        return "a socket";
    return "not a regular file";
}

/* Open path for reading without blocking and check it is a regular file; fd, or -1 with d set. */
static int open_regular(const char *path, struct diag *d)
{
    struct stat st;
    int fd, flags;

    if (strcmp(path, "-") == 0)
        return STDIN_FILENO;
    fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY);
    if (fd < 0)
        return diag_set(d, EXIT_BAD_INPUT, path, 0, 0, "cannot open: %s", strerror(errno));
    if (fstat(fd, &st) != 0) {
        int e = errno;
        close(fd);
        return diag_set(d, EXIT_BAD_INPUT, path, 0, 0, "cannot read: %s", strerror(e));
    }
    if (S_ISDIR(st.st_mode)) {
        close(fd);
        return diag_set(d, EXIT_BAD_INPUT, path, 0, 0, "cannot read: %s", strerror(EISDIR));
    }
    if (!S_ISREG(st.st_mode)) {
        close(fd);
        return diag_set(d, EXIT_BAD_INPUT, path, 0, 0,
                        "cannot read: %s, not a regular file (give - to read standard input)",
                        kind(&st));
    }
    flags = fcntl(fd, F_GETFL);
    if (flags >= 0)
        fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    return fd;
}

int infile_read(const char *path, size_t max, char **buf, size_t *len, struct diag *d)
{
    size_t cap = 0, n = 0;
    char *b = NULL;
    int fd = open_regular(path, d), e = 0;

    *buf = NULL;
    *len = 0;
    if (fd < 0)
        return -1;
    for (;;) {
        ssize_t got;
        if (n == cap) {
            /* Room for one byte past max, to tell "exactly max" from "more". */
            size_t ncap = cap ? 2 * cap : 65536;
            char *nb;
            if (ncap > max + 1)
                ncap = max + 1;
            if (ncap <= cap)
                break;
            nb = realloc(b, ncap + 1);
            if (nb == NULL) {
                e = ENOMEM;
                break;
            }
            b = nb;
            cap = ncap;
        }
        got = read(fd, b + n, cap - n);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0) {
            e = errno;
            break;
        }
        if (got == 0)
            break;
        n += (size_t)got;
    }
    if (fd != STDIN_FILENO)
        close(fd);
    if (e == 0 && n > max) {
        free(b);
        return diag_set(d, EXIT_BAD_INPUT, path, 0, 0, "file larger than %zu bytes", max);
    }
    if (e != 0) {
        free(b);
        if (e == ENOMEM)
            return diag_set(d, EXIT_SYSTEM, path, 0, 0, "out of memory");
        return diag_set(d, EXIT_BAD_INPUT, path, 0, 0, "cannot read: %s", strerror(e));
    }
    if (b == NULL && (b = malloc(1)) == NULL)
        return diag_set(d, EXIT_SYSTEM, path, 0, 0, "out of memory");
    b[n] = '\0';
    *buf = b;
    *len = n;
    return 0;
}
