/* bendrig: design a lab-scale bent-pipe hookload rig from a well survey. */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "config.h"
#include "cmd.h"

/* Print the list of commands. */
static void main_help(FILE *fp)
{
    int i;

    fputs("usage: bendrig COMMAND [OPTIONS] ARGS\n\n"
          "Design a lab-scale bent-pipe rig that reproduces the hookload of tripping\n"
          "drillpipe out through a build-up section.\n\ncommands:\n",
          fp);
    for (i = 0; cmd_table[i] != NULL; i++)
        fprintf(fp, "  %-10s %s\n", cmd_table[i]->name, cmd_table[i]->summary);
    fputs("\nRun 'bendrig help COMMAND' for a command's options.\n", fp);
}

/* Dispatch argv[1]; returns the exit status. */
static int dispatch(int argc, char **argv)
{
    const struct cmd_entry *e;
    const char *near;

    if (argc < 2) {
        main_help(stderr);
        return EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        main_help(stdout);
        return EXIT_OK;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("bendrig %s\n", PACKAGE_VERSION);
        return EXIT_OK;
    }
    if (strcmp(argv[1], "help") == 0) {
        if (argc < 3) {
            main_help(stdout);
            return EXIT_OK;
        }
        e = cmd_find(argv[2]);
        if (e != NULL) {
            cmd_help(e, stdout);
            return EXIT_OK;
        }
        argv[1] = argv[2];
    }
    e = cmd_find(argv[1]);
    if (e == NULL) {
        near = cmd_nearest(argv[1]);
        fprintf(stderr, "bendrig: '%s' is not a command", argv[1]);
        if (near != NULL)
            fprintf(stderr, "; did you mean '%s'?", near);
        fputs("\nRun 'bendrig --help' for the list of commands.\n", stderr);
        return EXIT_USAGE;
    }
    return cmd_dispatch(e, argc - 1, argv + 1);
}

int main(int argc, char **argv)
{
    int status;

    gsl_set_error_handler_off();
    status = dispatch(argc, argv);
    /* A full disk is an error, not silent truncation. */
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "bendrig: error writing output: %s\n", strerror(errno));
        return EXIT_SYSTEM;
    }
    return status;
}
