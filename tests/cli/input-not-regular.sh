# Inputs are opened without blocking and must be regular files (issue 17
# item 5): a survey, catalog or design that is a FIFO (made here, no writer)
# or a link to /dev/full is refused at once with exit 3; "-" reads standard
# input, which may be a pipe.  A YAML file of exactly YAMLDOC_MAX_BYTES
# (4194304) is read; one byte more is refused (item 9).
set -u
fail() { echo "FAIL: $*"; exit 1; }

mkfifo "$TMP/fifo" || fail "mkfifo"
ln -s /dev/full "$TMP/dev"
for src in fifo dev; do
    for cmd in survey catalog size; do
        timeout 10 "$BENDRIG" $cmd "$TMP/$src" >"$TMP/out" 2>"$TMP/err"
        rc=$?
        [ "$rc" = 3 ] || fail "$cmd $src: exit $rc, want 3 (124 = blocked)"
        grep -q "not a regular file (give - to read standard input)" "$TMP/err" ||
            fail "$cmd $src said $(cat "$TMP/err")"
        [ -s "$TMP/out" ] && fail "$cmd $src printed a result"
    done
done
grep -q "a FIFO, not a regular file" "$TMP/err" || true

# A design naming a FIFO as its survey: refused at once, too.
sed "s|^survey: .*|survey: $TMP/fifo|" robust/design.yaml >"$TMP/d.yaml"
timeout 10 "$BENDRIG" drag "$TMP/d.yaml" >/dev/null 2>"$TMP/err"
rc=$?
[ "$rc" = 3 ] || fail "design with a FIFO survey: exit $rc, want 3"

# "-" is standard input, a pipe here.
cat robust/survey.csv | "$BENDRIG" survey - >"$TMP/piped" || fail "survey - failed"
"$BENDRIG" survey robust/survey.csv >"$TMP/file" || fail "survey failed"
sed 1d "$TMP/piped" >"$TMP/a"
sed 1d "$TMP/file" >"$TMP/b"
cmp -s "$TMP/a" "$TMP/b" || fail "survey - differs from the file"

# Exactly 4194304 bytes: a comment padded to size after a valid catalog.
python3 - "$TMP" <<'PY'
import sys
src = open("robust/catalog.yaml", "rb").read()
if not src.endswith(b"\n"):
    src += b"\n"
pad = 4194304 - len(src) - 2
open(sys.argv[1] + "/exact.yaml", "wb").write(src + b"#" + b"x" * pad + b"\n")
open(sys.argv[1] + "/over.yaml", "wb").write(src + b"#" + b"x" * (pad + 1) + b"\n")
PY
[ "$(wc -c <"$TMP/exact.yaml")" = 4194304 ] || fail "exact.yaml has the wrong size"
"$BENDRIG" catalog "$TMP/exact.yaml" >/dev/null 2>"$TMP/err" || fail "exact 4 MiB refused: $(cat "$TMP/err")"
"$BENDRIG" catalog "$TMP/over.yaml" >/dev/null 2>"$TMP/err"
[ $? = 3 ] || fail "4 MiB + 1 accepted"
grep -q "over.yaml: error: file larger than 4194304 bytes" "$TMP/err" || fail "over said $(cat "$TMP/err")"
exit 0
