# No input makes bendrig run unbounded (issue 31, items 1 and 2).
# - A survey that is a FIFO (WITSML, .dev, CSV) and an xlsx workbook -o to a
#   FIFO with no reader are refused at once: open() with O_NONBLOCK and fstat,
#   or a stat before any blocking open.  Each run gets 5 s (a hang is killed
#   by timeout, exit 124).
# - A chain spring no element has (1e20 N/m) is refused at once.
# - A WITSML file holding a 60 MB comment, or a 60 MB attribute, is parsed in
#   one XML_Parse call: expat 2.5 fed 64 kB chunks re-scans a large token from
#   its start at each one (10 MB 1.1 s, 40 MB 10.7 s, quadratic), one call is
#   linear (about 1 s here).  Each run gets 15 s.
set -u
fail() { echo "FAIL: $*"; exit 1; }
mkfifo "$TMP/f.xml" "$TMP/f.dev" "$TMP/f.csv" "$TMP/f.xlsx" || fail "mkfifo"
for f in f.xml f.dev f.csv; do
    timeout 5 "$BENDRIG" survey "$TMP/$f" >"$TMP/out" 2>"$TMP/err"
    rc=$?
    [ "$rc" = 3 ] || fail "survey $f: exit $rc, want 3"
    grep -q "$f: error: cannot read: a FIFO, not a regular file" "$TMP/err" || fail "$(cat "$TMP/err")"
done
timeout 5 "$BENDRIG" size "$srcdir/designs/c47-buildup.yaml" --format xlsx -o "$TMP/f.xlsx" \
    >"$TMP/out" 2>"$TMP/err"
rc=$?
[ "$rc" = 4 ] || fail "size -o FIFO: exit $rc, want 4"
grep -q "cannot write a workbook to a device or FIFO" "$TMP/err" || fail "$(cat "$TMP/err")"

# A 1e20 N/m spring in the stepwise thesis chain: the implicit stepper (which
# auto picks, and whose estimate counts no stiffness) ran past 40 s (1e11 N/m
# took 9 s, 1e12 N/m over 30 s); refused at the spring instead.
sed 's/spring: 277310 N\/m/spring: 1e20 N\/m/' "$srcdir/designs/thesis-chain.yaml" >"$TMP/stiff.yaml"
timeout 5 "$BENDRIG" simulate "$TMP/stiff.yaml" >"$TMP/out" 2>"$TMP/err"
rc=$?
[ "$rc" = 3 ] || fail "simulate 1e20 N/m: exit $rc, want 3"
grep -q "stiff.yaml:12:86: error: simulation.chain spring (a spring of 1e+20 N/m) makes the chain ring at 3.1e+09 rad/s" "$TMP/err" ||
    fail "$(cat "$TMP/err")"

# The big tokens, around the C-47 trajectory "c47-m".
python3 - "$srcdir/tests/data/witsml/c47-buildup.xml" "$TMP" <<'EOF' || fail "python3"
import sys
body = open(sys.argv[1]).read()
i = body.index("<trajectorys")
j = i + len("<trajectorys")
open(sys.argv[2] + "/comment.xml", "w").write(body[:i] + "<!-- " + "x" * 60000000 + " -->\n" + body[i:])
open(sys.argv[2] + "/attr.xml", "w").write(body[:j] + ' a="' + "x" * 60000000 + '"' + body[j:])
EOF
for f in comment.xml attr.xml; do
    timeout 15 "$BENDRIG" survey --trajectory c47-m "$TMP/$f" >"$TMP/out" 2>"$TMP/err"
    rc=$?
    [ "$rc" = 0 ] || fail "survey $f: exit $rc, want 0: $(cat "$TMP/err")"
    grep -q "25 stations, MD 740.50 to 1408.50 m" "$TMP/out" || fail "$f: $(head -2 "$TMP/out")"
    rm -f "$TMP/$f"
done
exit 0
