# Blocks need not be cut from drillpipe: on a 5 in string (5 DP 19.50,
# 31.06 kg/m) in a 5-1/2 in 17 ppf lab casing (drift 4.767 in = 121.08 mm,
# blocks of at most 118.08 mm with the 3 mm clearance) with drillpipe chain
# candidates, `size --solve` proposes solid round bar, lightest first, and
# says why each candidate fails: the 4-3/4 DC on its OD (120.65 > 118.08
# mm), the 5 DP 19.50 on its 6-5/8 in tool joint, the slim drillpipe on its
# mass.  The proposal's kg/m is checked against rho pi d^2 / 4 with rho =
# 7850 kg/m3 computed here from its OD, not read from the program; then a
# check of that bar chain passes fit with the bar's OD as its block OD and
# bills it as bar stock.
set -e
D=bar/volve-slim-casing.yaml
"$BENDRIG" size "$D" --solve --format json >"$TMP/solve.json"
python3 - "$TMP/solve.json" <<'PY'
import json, math, sys
s = json.load(open(sys.argv[1]))
assert abs(s["od_max"] - (4.767 * 0.0254 - 0.003)) < 1e-9, s["od_max"]
assert s["meet_candidates"] == 0
p = {x["pipe"]: x for x in s["pipes"]}
prop = p[s["proposed"]]
assert prop["kind"] == "bar" and prop["solid"] and prop["meets"], prop
d = prop["od"]
want = 7850 * math.pi * d * d / 4
assert abs(prop["mass"] - want) < 1e-9 * want, (prop["mass"], want)
assert prop["block_od"] == d and d <= s["od_max"]
# lightest first: nothing that meets it is lighter than the proposal
assert all(x["mass"] >= prop["mass"] for x in s["pipes"] if x["meets"])
dc = p["4-3/4 DC"]
assert dc["candidate"] and not dc["meets"] and dc["fails"] == "od", dc
assert dc["reason"] == "OD 120.65 > 118.08 mm", dc["reason"]
tj = p["5 DP 19.50"]
assert tj["fails"] == "od" and tj["reason"].startswith("tool-joint OD 168.2"), tj
for n in ("3-1/2 DP 15.50", "4 DP 15.70", "4-1/2 DP 20.00"):
    assert p[n]["fails"] == "mass" and p[n]["reason"].startswith("mass "), p[n]
print(s["proposed"])
PY
bar=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["proposed"])' "$TMP/solve.json")
"$BENDRIG" size "$D" --solve >"$TMP/solve.txt"
grep -q '^  4-3/4 DC fails on its OD 120.65 > 118.08 mm$' "$TMP/solve.txt"
grep -q "^proposed: $bar (bar: solid, no bore, no tool joint), [0-9.]* kg/m at OD [0-9.]* mm" "$TMP/solve.txt"
"$BENDRIG" check "$D" --set "lab.chain_pipes=[$bar]" --table bill >"$TMP/bill.txt"
grep -q "^ *chain bar stock .* $bar (solid round bar, OD " "$TMP/bill.txt"
"$BENDRIG" check "$D" --set "lab.chain_pipes=[$bar]" --format csv >"$TMP/check.csv"
grep -q "^5 DP 19.50,$bar,fit,PASS," "$TMP/check.csv"
