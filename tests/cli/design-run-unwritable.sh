# An output directory that cannot be made or written: a clear message, exit
# status 4 (system error), and no partial files anywhere.
set -e
D=../../designs/c47-buildup.yaml
: >"$TMP/afile"
rc=0
"$BENDRIG" design $D -o "$TMP/afile/out" >"$TMP/stdout" 2>"$TMP/stderr" || rc=$?
test "$rc" = 4
test ! -s "$TMP/stdout"
grep -q "^bendrig: $TMP/afile/out: error: cannot create the output directory: Not a directory$" "$TMP/stderr"
rc=0
"$BENDRIG" design $D -o "$TMP/afile" >"$TMP/stdout" 2>"$TMP/stderr" || rc=$?
test "$rc" = 4
grep -q "^bendrig: $TMP/afile: error: cannot write the results: not a directory$" "$TMP/stderr"
test ! -s "$TMP/afile"
# A read-only directory (only meaningful when not root: root may write anyway).
if [ "$(id -u)" != 0 ]; then
    mkdir "$TMP/ro" && chmod 555 "$TMP/ro"
    rc=0
    "$BENDRIG" design $D -o "$TMP/ro" >/dev/null 2>"$TMP/stderr" || rc=$?
    test "$rc" = 4
    grep -q 'cannot write into the output directory: Permission denied' "$TMP/stderr"
    test -z "$(ls -A "$TMP/ro")"
    chmod 755 "$TMP/ro"
fi
test "$(ls -A "$TMP" | grep -v "^\.log$" | sort | tr "\n" " ")" = "afile stderr stdout "
