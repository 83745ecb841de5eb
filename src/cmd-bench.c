/* bendrig bench: not implemented yet (placeholder until its issue lands). */
#include <stdio.h>

#include "cmd.h"

extern const struct cmd_entry cmd_bench_entry;
static int run(int argc, char **argv)
{
    struct cmd_opts o;
    int status;

    if (cmd_parse(&cmd_bench_entry, argc, argv, NULL, NULL, NULL, &o, &status) < 0)
        return status;
    fputs("bendrig: bench: not implemented yet\n", stderr);
    return EXIT_SYSTEM;
}

const struct cmd_entry cmd_bench_entry = {
    .name = "bench",
    .summary = "(not implemented yet)",
    .usage = "ARGS",
    .min_args = 0,
    .max_args = -1,
    .run = run,
};
