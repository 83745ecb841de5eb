# -o respects what it replaces (issue 17 item 1): a device or FIFO is written
# in place (never renamed over), a symbolic link's target is replaced and the
# link kept, the mode and owner of the old file are kept, and a read-only
# file is refused (exit 4, untouched).  The device is reached through a
# symbolic link to /dev/full made here; the FIFO is made by the test.
set -u
fail() { echo "FAIL: $*"; exit 1; }

# /dev/full through a link: "No space left on device", exit 4, link and device unchanged.
ln -s /dev/full "$TMP/full"
"$BENDRIG" survey robust/survey.csv -o "$TMP/full" >"$TMP/o" 2>"$TMP/e"
rc=$?
[ "$rc" = 4 ] || fail "-o link to /dev/full: exit $rc, want 4"
grep -q "No space left on device" "$TMP/e" || fail "-o /dev/full: said $(cat "$TMP/e")"
[ -L "$TMP/full" ] || fail "the link to /dev/full was replaced"
[ -c /dev/full ] || fail "/dev/full is no longer a device"
[ -z "$(ls "$TMP" | grep tmp)" ] || fail "left a temporary file"

# A FIFO: written in place; the reader gets the table, the FIFO stays a FIFO.
mkfifo "$TMP/fifo" || fail "mkfifo"
cat "$TMP/fifo" >"$TMP/fromfifo" &
reader=$!
"$BENDRIG" survey robust/survey.csv -o "$TMP/fifo" || fail "-o FIFO failed"
wait $reader
[ -p "$TMP/fifo" ] || fail "the FIFO was replaced by a regular file"
"$BENDRIG" survey robust/survey.csv >"$TMP/want" || fail "survey to stdout"
cmp -s "$TMP/fromfifo" "$TMP/want" || fail "the FIFO reader got something else"

# A symbolic link: the target is replaced, the link stays a link.
echo old >"$TMP/target.txt"
ln -s target.txt "$TMP/link.txt"
"$BENDRIG" survey robust/survey.csv -o "$TMP/link.txt" || fail "-o symlink failed"
[ -L "$TMP/link.txt" ] || fail "the symbolic link was replaced by a file"
cmp -s "$TMP/target.txt" "$TMP/want" || fail "the link's target was not replaced"

# A dangling link: its target is created.
ln -s made.txt "$TMP/dangling.txt"
"$BENDRIG" survey robust/survey.csv -o "$TMP/dangling.txt" || fail "-o dangling link failed"
[ -L "$TMP/dangling.txt" ] && cmp -s "$TMP/made.txt" "$TMP/want" || fail "dangling link"

# Mode kept: a 0600 file stays 0600, a 0640 file 0640.
for m in 600 640; do
    echo old >"$TMP/m$m.txt"
    chmod "$m" "$TMP/m$m.txt"
    "$BENDRIG" survey robust/survey.csv -o "$TMP/m$m.txt" || fail "-o mode $m failed"
    [ "$(stat -c %a "$TMP/m$m.txt")" = "$m" ] || fail "mode $m became $(stat -c %a "$TMP/m$m.txt")"
done

# Owner kept where the process may set it (as root, any owner).
if [ "$(id -u)" = 0 ]; then
    echo old >"$TMP/own.txt"
    chown 65534:65534 "$TMP/own.txt"
    "$BENDRIG" survey robust/survey.csv -o "$TMP/own.txt" || fail "-o owned file failed"
    [ "$(stat -c %u:%g "$TMP/own.txt")" = 65534:65534 ] || fail "owner became $(stat -c %u:%g "$TMP/own.txt")"
fi

# Read-only: refused with exit 4, content and mode unchanged.
echo "read only" >"$TMP/ro.txt"
chmod 444 "$TMP/ro.txt"
"$BENDRIG" survey robust/survey.csv -o "$TMP/ro.txt" >"$TMP/o" 2>"$TMP/e"
rc=$?
[ "$rc" = 4 ] || fail "-o read-only: exit $rc, want 4"
grep -q "read-only" "$TMP/e" || fail "-o read-only said $(cat "$TMP/e")"
[ "$(cat "$TMP/ro.txt")" = "read only" ] || fail "the read-only file was replaced"

# A directory: refused, exit 4.
mkdir "$TMP/dir"
"$BENDRIG" survey robust/survey.csv -o "$TMP/dir" >"$TMP/o" 2>"$TMP/e"
[ $? = 4 ] || fail "-o directory: want exit 4"
grep -q "Is a directory" "$TMP/e" || fail "-o directory said $(cat "$TMP/e")"

# /dev/stdout (a descriptor link) is written in place, into the pipe.
"$BENDRIG" survey robust/survey.csv -o /dev/stdout | cmp -s - "$TMP/want" || fail "-o /dev/stdout"
exit 0
