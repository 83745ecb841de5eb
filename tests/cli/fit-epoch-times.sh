# A rig log's absolute times do not change the answer (issue 17 item 6): the
# same log shifted to Unix-epoch seconds (1.7e9 s) or by 1e12 s fits the same
# friction, damping and bias as the log starting at 0, since times are taken
# from the first sample.  A gap of 1e6 s (more than RIGLOG_MAX_GAP_FACTOR =
# 1000 median steps) is refused, naming its line: it holds separate runs.
set -u
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$TMP/e"
for off in 1700000000 1000000000000; do
    python3 - "$off" fit/small-log.csv "$TMP/e/small-log-$off.csv" <<'PY'
import sys
from decimal import Decimal
off = Decimal(sys.argv[1])
out = []
for line in open(sys.argv[2]):
    if line[:1].isdigit():
        t, rest = line.split(",", 1)
        line = "%s,%s" % (Decimal(t) + off, rest)
    out.append(line)
open(sys.argv[3], "w").write("".join(out))
PY
    sed "s|logs: small-log.csv|logs: small-log-$off.csv|" fit/small.yaml >"$TMP/e/small-$off.yaml"
done
cp fit/small.yaml fit/small-log.csv "$TMP/e/"
"$BENDRIG" fit "$TMP/e/small.yaml" --format json >"$TMP/base.json" 2>"$TMP/err" || fail "base fit: $(cat "$TMP/err")"
for off in 1700000000 1000000000000; do
    "$BENDRIG" fit "$TMP/e/small-$off.yaml" --format json >"$TMP/off.json" 2>"$TMP/err" ||
        fail "fit at +$off s: $(cat "$TMP/err")"
    python3 - "$TMP/base.json" "$TMP/off.json" "$off" <<'PY' || exit 1
import json, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
def nums(x, path=""):
    """every number in the fit result but the optimizer's work counts"""
    if isinstance(x, dict):
        for k, v in x.items():
            if k not in ("file", "design", "simulations", "iterations", "evaluations"):
                yield from nums(v, path + "." + k)
    elif isinstance(x, list):
        for i, v in enumerate(x):
            yield from nums(v, "%s[%d]" % (path, i))
    elif isinstance(x, (int, float)) and not isinstance(x, bool):
        yield path, float(x)
na, nb = dict(nums(a)), dict(nums(b))
assert na.keys() == nb.keys(), (na.keys(), nb.keys())
for k in na:
    va, vb = na[k], nb[k]
    # 1e12 s + 0.01 s steps: a double resolves 1.2e-4 s there, so the times
    # themselves are read 1 % off; the fit still agrees to 0.1 %.
    tol = (1e-5 if sys.argv[3] == "1700000000" else 1e-3) * max(abs(va), 1.0)
    if abs(va - vb) > tol:
        print("FAIL: +%s s: %s = %r, want %r" % (sys.argv[3], k, vb, va))
        sys.exit(1)
PY
done

# A 1e6 s gap: refused at the sample after it.
python3 - fit/small-log.csv "$TMP/e/gap-log.csv" <<'PY'
import sys
from decimal import Decimal
out, n = [], 0
for line in open(sys.argv[1]):
    if line[:1].isdigit():
        n += 1
        if n > 150:
            t, rest = line.split(",", 1)
            line = "%s,%s" % (Decimal(t) + 1000000, rest)
    out.append(line)
open(sys.argv[2], "w").write("".join(out))
PY
sed "s|logs: small-log.csv|logs: gap-log.csv|" fit/small.yaml >"$TMP/e/gap.yaml"
"$BENDRIG" fit "$TMP/e/gap.yaml" >"$TMP/out" 2>"$TMP/err"
rc=$?
[ "$rc" = 3 ] || fail "1e6 s gap: exit $rc, want 3"
grep -q "gap-log.csv:153:1: error: gap of 1e+06 s after 1.49 s (line 152) is more than 1000 median steps" "$TMP/err" ||
    fail "gap said $(cat "$TMP/err")"
exit 0
