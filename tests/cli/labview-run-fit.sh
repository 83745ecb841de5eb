# Issue 32's must-show: a LabVIEW run of the fit example (load cells in volts
# with a calibration, encoder in mm, 50 Hz hum and drive spikes; written by
# the independent script tests/data/labview/make-run.py, rerun here and
# compared byte for byte with the committed files) read as .lvm and as .tdms
# gives the fit of the clean CSV log of the same run: friction within 0.5 %,
# damping within 10 %.
set -u
fail() { echo "FAIL: $*"; exit 1; }
command -v python3 >/dev/null 2>&1 || exit 77

python3 labview/make-run.py "$srcdir" "$TMP" || fail "make-run.py failed"
for f in run.lvm run.tdms run-calibration.txt; do
    cmp -s "$TMP/$f" "labview/$f" || fail "labview/$f is not what make-run.py writes"
done

"$BENDRIG" fit "$srcdir/designs/fit-example.yaml" --format json >"$TMP/csv.json" ||
    fail "fit of the clean CSV log failed"
for fmt in lvm tdms; do
    "$BENDRIG" fit "labview/run-$fmt.yaml" --format json >"$TMP/$fmt.json" ||
        fail "fit of run.$fmt failed"
    python3 - "$TMP/csv.json" "$TMP/$fmt.json" "$fmt" <<'PY' || exit 1
import json, sys
clean, got = (json.load(open(p)) for p in sys.argv[1:3])
def est(r):
    return {p["name"]: p["value"] for p in r["parameters"]}
c, g = est(clean), est(got)
df = abs(g["friction"] - c["friction"]) / c["friction"]
dd = abs(g["damping"] - c["damping"]) / c["damping"]
print("%s: friction %.6f (clean %.6f, %.3f %%), damping %.2f (clean %.2f, %.2f %%)"
      % (sys.argv[3], g["friction"], c["friction"], 100 * df, g["damping"], c["damping"], 100 * dd))
if df > 0.005 or dd > 0.10:
    print("FAIL: %s: friction or damping off the clean fit" % sys.argv[3])
    sys.exit(1)
PY
done
