# A bad cell far into a long line is quoted as a window around the caret
# (DIAG_SOURCE_WIDTH = 160 bytes, "..." at a cut end), not the whole line
# and a caret line padded by the cell's offset (issue 17 item 9).
set -u
fail() { echo "FAIL: $*"; exit 1; }
python3 - "$TMP/s.csv" <<'PY'
import sys
with open(sys.argv[1], "w") as f:
    f.write("md [m],inc [deg],azi [deg]\n0,0,0\n")
    f.write("100," + " " * 1000000 + "x5,0\n")
PY
"$BENDRIG" survey "$TMP/s.csv" >/dev/null 2>"$TMP/err"
[ $? = 3 ] || fail "bad cell accepted"
size=$(wc -c <"$TMP/err")
[ "$size" -lt 1000 ] || fail "stderr is $size bytes"
# The caret still points at the bad cell: the character above it is the x.
python3 - "$TMP/err" <<'PY' || exit 1
import sys
lines = open(sys.argv[1]).read().split("\n")
src = [l for l in lines if l.startswith("    3 | ")][0]
car = [l for l in lines if l.strip().startswith("|") and l.rstrip().endswith("^")][0]
pos = len(car.rstrip()) - 1
if src[pos] != "x" or not src.startswith("    3 | ..."):
    print("FAIL: caret at %r in %r" % (src[pos], src[:40]))
    sys.exit(1)
PY
exit 0
