# An output file in a missing directory: exit status 4, a message naming the
# file, and nothing written.
set -e
for cmd in report layout; do
    rc=0
    "$BENDRIG" $cmd ../../designs/c47-buildup.yaml -o "$TMP/no/such/$cmd.pdf" 2>"$TMP/err" || rc=$?
    test "$rc" = 4
    grep -qx "bendrig: $TMP/no/such/$cmd.pdf: error: cannot write: No such file or directory" "$TMP/err"
done
test "$(ls -A "$TMP" | grep -v "^\.log$")" = err
