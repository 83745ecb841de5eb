# Every CSV a design run writes is full precision (issue 31, item 8): the
# shortest text that reads back as the double, as `bendrig survey --format csv`
# writes.  hkl.csv's froude lab time is the field time / sqrt(factor) to the
# last bit (it printed 6 digits: 0.0122352 then steps that jittered between
# 0.0122 and 0.0123 s); report-survey.csv has the survey CSV's header style
# (was md_m, ...) and its trajectory to the last bit.
set -eu
fail() { echo "FAIL: $*"; exit 1; }
d="$srcdir/designs/c47-buildup.yaml"
"$BENDRIG" design "$d" -o "$TMP/out" >/dev/null 2>"$TMP/err" || [ $? = 1 ] || fail "$(cat "$TMP/err")"
"$BENDRIG" survey --format csv "$srcdir/designs/c47-buildup-survey.csv" >"$TMP/survey.csv"
python3 - "$TMP/out/hkl.csv" "$TMP/out/report-survey.csv" "$TMP/survey.csv" <<'PY' || fail "not full precision"
import csv, math, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["scaling"] == "froude"]
assert len(rows) > 10, len(rows)
# the froude time factor is sqrt(factor), factor 66.8 (section 668 m / 10 m)
for r in rows:
    ft, lt = float(r["field time [s]"]), float(r["lab time [s]"])
    assert abs(lt - ft / math.sqrt(66.8)) <= 4e-16 * max(lt, 1e-300), (ft, lt)
steps = [float(b["lab time [s]"]) - float(a["lab time [s]"]) for a, b in zip(rows, rows[1:])]
assert max(steps) - min(steps) < 1e-12, (min(steps), max(steps))
rep = list(csv.DictReader(open(sys.argv[2])))
sur = list(csv.DictReader(open(sys.argv[3])))
assert list(rep[0])[:6] == ["MD [m]", "Inc [deg]", "Azi [deg]", "TVD [m]", "North [m]", "East [m]"], list(rep[0])
assert len(rep) == len(sur)
for a, b in zip(rep, sur):
    for k in ("MD [m]", "Inc [deg]", "Azi [deg]", "TVD [m]", "North [m]", "East [m]"):
        assert a[k] == b[k], (k, a[k], b[k])
print("# hkl.csv: %d froude rows, lab time step %.17g s" % (len(rows), steps[0]))
PY
exit 0
