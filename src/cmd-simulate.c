/* bendrig simulate: not implemented yet (placeholder until its issue lands). */
#include <stdio.h>

#include "cmd.h"

extern const struct cmd_entry cmd_simulate_entry;
static int run(int argc, char **argv)
{
    struct cmd_opts o;
    int status;

    if (cmd_parse(&cmd_simulate_entry, argc, argv, NULL, NULL, NULL, &o, &status) < 0)
        return status;
    fputs("bendrig: simulate: not implemented yet\n", stderr);
    return EXIT_SYSTEM;
}

const struct cmd_entry cmd_simulate_entry = {
    .name = "simulate",
    .summary = "(not implemented yet)",
    .usage = "ARGS",
    .min_args = 0,
    .max_args = -1,
    .run = run,
};
