# A WITSML trajectory whose stations, but the tie-in, have no <azi> (as
# Volve's "Preload Test" has it) and give tvd, dispNs and dispEw is read from
# those positions (issue 31, item 5): built here from the real Volve F-9 A
# file (tests/data/witsml/positions-only.xml is that file without 24 of its
# 25 azi elements), its inclinations and azimuths come back within 0.05 deg
# of the ones the full file gives (below 0.5 deg inclination an azimuth is
# ill-defined and is not compared).  Standard input is read as WITSML too.
set -u
fail() { echo "FAIL: $*"; exit 1; }
D="$srcdir/tests/data"
"$BENDRIG" survey --format csv "$D/real/volve-15_9-F-9A.xml" >"$TMP/full.csv" 2>"$TMP/err" || fail "$(cat "$TMP/err")"
"$BENDRIG" survey --format csv - <"$D/witsml/positions-only.xml" >"$TMP/pos.csv" 2>"$TMP/err" || fail "$(cat "$TMP/err")"
python3 - "$TMP/full.csv" "$TMP/pos.csv" <<'PY' || fail "inclinations or azimuths differ"
import csv, sys
a, b = (list(csv.DictReader(open(f))) for f in sys.argv[1:3])
assert len(a) == len(b) == 25, (len(a), len(b))
worst = 0
for x, y in zip(a, b):
    di = abs(float(x["Inc [deg]"]) - float(y["Inc [deg]"]))
    da = abs((float(x["Azi [deg]"]) - float(y["Azi [deg]"]) + 180) % 360 - 180)
    worst = max(worst, di, da if float(x["Inc [deg]"]) > 0.5 else 0)
sys.stderr.write("# largest inclination/azimuth difference %.4f deg\n" % worst)
sys.exit(0 if worst < 0.05 else 1)
PY
exit 0
