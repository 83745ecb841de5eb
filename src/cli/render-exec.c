/* Running the drawing commands in the bendrig-render helper (see cmd.h). */
#include "cmd.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "catalog.h"

/* The helper's file name. */
#define RENDER_HELPER "bendrig-render"

int cmd_run_renderer(char **argv)
{
    static char path[4096];
    const char *env = getenv("BENDRIG_RENDER");

    if (env != NULL && *env != '\0')
        snprintf(path, sizeof path, "%s", env);
#ifdef BUILDDIR
    else if (catalog_in_build_tree())
        snprintf(path, sizeof path, "%s/%s", BUILDDIR, RENDER_HELPER);
#endif
    else
        snprintf(path, sizeof path, "%s/%s", PKGLIBEXECDIR, RENDER_HELPER);
    fflush(stdout);
    argv[0] = path;
    execv(path, argv);
    fprintf(stderr, "bendrig: cannot run the renderer %s: %s\n", path, strerror(errno));
    return EXIT_SYSTEM;
}
