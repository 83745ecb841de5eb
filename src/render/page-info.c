/*
 * The parts of the pager that need no cairo (page.h): the output formats by
 * name.  In the core library, so the commands that do not draw (and the
 * bendrig program, which runs the drawing commands in the bendrig-render
 * helper) link no rendering library.
 */
#include "page.h"

#include <stdlib.h>
#include <string.h>

#include "names.h"

/* Does path end in ext (case-insensitive)? */
static int has_ext(const char *path, const char *ext)
{
    size_t n = strlen(path), e = strlen(ext), i;

    if (n < e)
        return 0;
    for (i = 0; i < e; i++) {
        char a = path[n - e + i], b = ext[i];
        if (a >= 'A' && a <= 'Z')
            a = (char)(a - 'A' + 'a');
        if (a != b)
            return 0;
    }
    return 1;
}

static const char *const format_names[] = {"pdf", "svg", "png"};

enum page_format page_format_of(const char *path)
{
    return has_ext(path, ".svg") ? PAGE_SVG : has_ext(path, ".png") ? PAGE_PNG : PAGE_PDF;
}

int page_format_parse(const char *s, enum page_format *f)
{
    static const enum page_format fs[] = {PAGE_PDF, PAGE_SVG, PAGE_PNG};
    int i = names_index(format_names, sizeof fs / sizeof fs[0], s);

    if (i >= 0)
        *f = fs[i];
    return i < 0 ? -1 : 0;
}

const char *page_format_name(enum page_format f)
{
    return f == PAGE_SVG ? "svg" : f == PAGE_PNG ? "png" : "pdf";
}
