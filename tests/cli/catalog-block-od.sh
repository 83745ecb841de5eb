# `bendrig catalog` shows the OD the fit check uses: a block cut from
# 3-1/2 HWDP 25.30 passes the casing with its 4.75 in tool joint (120.65 mm,
# = 4.75 x 25.4 here), not its 88.9 mm body, and `check`'s fit clearance is
# the drift less that same OD; a bar's block OD is its OD and its ID 0.
set -eu
"$BENDRIG" catalog --format csv >"$TMP/cat.csv"
"$BENDRIG" check ../../designs/volve-f12-buildup.yaml --set 'lab.chain_pipes=[3-1/2 HWDP 25.30]' \
    --format csv >"$TMP/check.csv" || true
python3 - "$TMP" <<'PY'
import csv, sys
tmp = sys.argv[1]
cat = {r["Id"]: r for r in csv.DictReader(open(tmp + "/cat.csv"))}
hw = cat["3-1/2 HWDP 25.30"]
assert abs(float(hw["OD [mm]"]) - 3.5 * 25.4) < 1e-9, hw
assert abs(float(hw["Block OD [mm]"]) - 4.75 * 25.4) < 1e-9, hw
bar = cat["100 mm BAR"]
assert bar["Kind"] == "bar" and float(bar["ID [mm]"]) == 0 and float(bar["Block OD [mm]"]) == 100
fit = [r for r in csv.reader(open(tmp + "/check.csv")) if r[2] == "fit"][0]
# the Volve lab casing: API 5-1/2 in 14 ppf, drift 4.887 in
want = (4.887 - 4.75) * 0.0254
assert abs(float(fit[4]) - want) < 1e-12, (fit, want)
assert "tool joint OD 120.6 mm" in fit[7], fit
print("catalog block OD = the fit check's")
PY
