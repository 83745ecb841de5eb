/* Unit tests for the out module: atomic files, JSON and tables. */
#include <stdlib.h>
#include <unistd.h>

#include "out.h"
#include "testlib.h"

/* Read a whole small file into buf; returns its length or -1. */
static long slurp(const char *path, char *buf, size_t n)
{
    FILE *fp = fopen(path, "r");
    size_t len;

    if (fp == NULL)
        return -1;
    len = fread(buf, 1, n - 1, fp);
    buf[len] = '\0';
    fclose(fp);
    return (long)len;
}

int main(void)
{
    char dir[] = "/tmp/bendrig-test-outXXXXXX", path[256], buf[4096];
    struct out o;
    struct diag d;
    struct json j;
    struct table *t;

    if (mkdtemp(dir) == NULL)
        return 1;
    snprintf(path, sizeof path, "%s/a.txt", dir);

    /* An aborted write leaves nothing behind. */
    test_ok(out_open(&o, path, &d) == 0, "out_open on a writable path");
    fputs("partial", o.fp);
    out_abort(&o);
    test_ok(access(path, F_OK) != 0, "out_abort leaves no file");

    /* A committed write appears whole. */
    out_open(&o, path, &d);
    fputs("whole\n", o.fp);
    test_ok(out_commit(&o, &d) == 0, "out_commit succeeds");
    test_ok(slurp(path, buf, sizeof buf) == 6 && strcmp(buf, "whole\n") == 0,
            "committed file has the content");

    /* A failed write does not replace an existing file. */
    out_open(&o, path, &d);
    fputs("new", o.fp);
    out_abort(&o);
    slurp(path, buf, sizeof buf);
    test_str(buf, "whole\n", "aborted write keeps the old file");

    /* An unwritable directory is a system error. */
    test_ok(out_open(&o, "/nonexistent-dir/x.csv", &d) != 0 && d.status == EXIT_SYSTEM,
            "unwritable path gives EXIT_SYSTEM");

    /* JSON: separators, nesting, non-finite numbers as null. */
    out_open(&o, path, &d);
    json_init(&j, o.fp);
    json_obj_begin(&j);
    json_kv_num(&j, "factor", 66.8);
    json_key(&j, "xs");
    json_arr_begin(&j);
    json_num(&j, 1);
    json_num(&j, NAN);
    json_str(&j, "a\"b");
    json_arr_end(&j);
    json_kv_bool(&j, "ok", 1);
    json_obj_end(&j);
    out_commit(&o, &d);
    slurp(path, buf, sizeof buf);
    test_str(buf, "{\"factor\":66.8,\"xs\":[1,null,\"a\\\"b\"],\"ok\":true}\n", "json text");

    /* Tables: CSV header "name [unit]", fixed decimals, no "-0". */
    t = table_alloc(2);
    table_column(t, 0, "md", "m", 1);
    table_column(t, 1, "pipe", NULL, 0);
    table_num(t, 740.52);
    table_str(t, "2-3/8, DP");
    table_num(t, -0.01);
    table_str(t, "x");
    out_open(&o, path, &d);
    table_print(t, o.fp, OUT_CSV);
    out_commit(&o, &d);
    table_free(t);
    slurp(path, buf, sizeof buf);
    test_str(buf, "md [m],pipe\n740.5,\"2-3/8, DP\"\n0.0,x\n", "csv text");

    unlink(path);
    rmdir(dir);
    return test_done();
}
