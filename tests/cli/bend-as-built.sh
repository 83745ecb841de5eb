# The pipe as built (lab.as_built).  (1) The schedule `bend --format csv`
# writes, given back as the pipe as built, reads what the design reads
# (check's reading, the rig model) within 0.1 %.  (2) The bending tolerance
# e of `bend --tolerance` holds: every radius off by e / 2 (R (1 + e / 2),
# angle a / (1 + e / 2): the same arc lengths) passes the reading check, off
# by 1.5 e it does not (the check then says WARN); the error goes the way that binds (the smaller of the
# larger-radius and smaller-radius tolerances).
set -u
fail() { echo "FAIL: $*"; exit 1; }
src=../../designs/c47-buildup.yaml
surv=$(cd ../../designs && pwd)/c47-buildup-survey.csv
# a copy of the design with its survey by absolute path and lab.as_built FILE
design() {
    sed -e "s|file: c47-buildup-survey.csv|file: $surv|" \
        -e "s|^  low_side_max: 0.15|  low_side_max: 0.15\n  as_built: $1|" $src >"$2"
}
# the reading check of pair $2,$3 in the check JSON $1: "status value"
reading() {
    python3 - "$1" "$2" "$3" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
for p in d["pairs"]:
    if p["pipe"] == sys.argv[2] and p["chain"] == sys.argv[3]:
        c = [c for c in p["checks"] if c["id"] == "reading"][0]
        print(c["status"], repr(c["value"]))
PY
}
"$BENDRIG" bend $src --tolerance --format json >"$TMP/tol.json" || fail "bend --tolerance"
set -- $(python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
sign = 1 if d["radius_tolerance_larger"] <= d["radius_tolerance_smaller"] else -1
print(d["radius_tolerance"], sign, d["pipe"].replace(" ", "_"), d["chain"].replace(" ", "_"))
' "$TMP/tol.json")
tol=$1 sign=$2 pipe=$(echo "$3" | tr _ ' ') chain=$(echo "$4" | tr _ ' ')
[ -n "$tol" ] || fail "no radius_tolerance"
"$BENDRIG" check $src --format json >"$TMP/design.json"
set -- $(reading "$TMP/design.json" "$pipe" "$chain")
want=$2
[ "$1" = PASS ] || fail "the design's own reading check: $1"

# (1) the schedule given back
"$BENDRIG" bend $src --format csv >"$TMP/as.csv" || fail "bend --format csv"
design "$TMP/as.csv" "$TMP/as.yaml"
"$BENDRIG" check "$TMP/as.yaml" --format json >"$TMP/as.json" 2>"$TMP/as.err" ||
    fail "check of the as-built design: $(cat "$TMP/as.err")"
set -- $(reading "$TMP/as.json" "$pipe" "$chain")
python3 -c "import sys; g, w = float(sys.argv[1]), float(sys.argv[2]); \
print('as built %.6f N, as designed %.6f N, %.2g %%' % (g, w, 100 * abs(g / w - 1))); \
sys.exit(abs(g / w - 1) > 1e-3)" "$2" "$want" || fail "as-built reading differs by more than 0.1 %"

# (2) radii off by k x the tolerance, in the binding direction
for k in 0.5 1.5; do
    python3 - "$TMP/as.csv" "$tol" "$sign" "$k" >"$TMP/off.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
e = float(sys.argv[3]) * float(sys.argv[4]) * float(sys.argv[2])
print(",".join(rows[0]))
for feed, rot, ang, rad in rows[1:]:
    if float(ang) == 0:
        print(",".join([feed, rot, ang, rad]))
    else:
        print("%s,%s,%.17g,%.17g" % (feed, rot, float(ang) / (1 + e), float(rad) * (1 + e)))
PY
    design "$TMP/off.csv" "$TMP/off.yaml"
    "$BENDRIG" check "$TMP/off.yaml" --format json >"$TMP/off.json" 2>/dev/null
    set -- $(reading "$TMP/off.json" "$pipe" "$chain")
    echo "radii off by $k x $tol ($sign): reading $1 ($2 N)"
    if [ "$k" = 0.5 ]; then [ "$1" = PASS ] || fail "$k x tolerance: $1, want PASS"; fi
    if [ "$k" = 1.5 ]; then [ "$1" != PASS ] || fail "$k x tolerance: $1, want WARN"; fi
done
exit 0
