# Dynamic similarity by design (issue 28): the stock C-47 design with only
# `lab.scaling: froude` added reproduces the field's dynamic hookload.
# The default lab.inertia under froude is an inertia trolley on the lower
# wire, sized so that the rig's lower end carries the string below's mass /
# f: 4.85 lb/ft x 1.488164 kg/m per lb/ft x 2929.1 m / 66.8 = 316.48 kg, of
# which the counterweight to order (127.74 kg over the transition pipe's
# capstan 1.135386) gives 145.03 kg, so the trolley is (316.48 - 145.03) /
# 1.135386 = 151.01 kg (computed below in python from those inputs).
# verify: rise ratio within 0.8-1.25, static and peak within 2 %; check's
# dynamic check PASSes; the trolley is in the bill, on the drawing and in
# the report.  Without the part (lab.inertia: none) the froude design FAILs
# the dynamic check (rise ratio about 0.5) and check exits 1; the stock
# design asked to be about the dynamics (lab.experiment: dynamic) FAILs.
set -eu
sed 's/^lab:$/lab:\n  scaling: froude/' ../../designs/c47-buildup.yaml >"$TMP/c47f.yaml"
cp ../../designs/c47-buildup-survey.csv "$TMP/"
"$BENDRIG" verify "$TMP/c47f.yaml" --scaling froude --format json >"$TMP/v.json"
"$BENDRIG" check "$TMP/c47f.yaml" --format json >"$TMP/c.json"
python3 - "$TMP" <<'PY'
import json, sys
tmp = sys.argv[1]
v = json.loads(open(tmp + "/v.json").readline())
assert 0.8 <= v["rise_ratio"] <= 1.25, v["rise_ratio"]
assert abs(v["error"]["static"]) < 0.02 and abs(v["error"]["peak"]) < 0.02, v["error"]
target = 4.85 * 1.488164 * (1829.5 + 1099.6) / 66.8
cap, m_cw = 1.135386, v["counterweight"]
want = (target - cap * m_cw) / cap
assert v["inertia"] == "trolley" and abs(v["inertia_mass"] - want) < 0.01, (v["inertia_mass"], want)
c = json.load(open(tmp + "/c.json"))
pair = [p for p in c["pairs"] if p["pipe"] == "2-3/8 DP 4.85" and p["chain"] == "2-7/8 DP 6.85"][0]
dyn = [x for x in pair["checks"] if x["id"] == "dynamic"]
assert len(dyn) == 1 and dyn[0]["status"] == "PASS", dyn
assert any(b["part"] == "inertia trolley" and abs(b["quantity"] - want) < 0.01 for b in c["bill"]), c["bill"]
print("froude C-47: rise ratio %.4f, static %+.3f %%, peak %+.3f %%, trolley %.2f kg (want %.2f)"
      % (v["rise_ratio"], 100 * v["error"]["static"], 100 * v["error"]["peak"], v["inertia_mass"], want))
PY
"$BENDRIG" design "$TMP/c47f.yaml" -o "$TMP/out" >/dev/null
pdftotext "$TMP/out/layout.pdf" - | tr -s ' \n' '  ' | grep -q "inertia trolley 151 kg, rails 1.07 m"
pdftotext "$TMP/out/report.pdf" - | tr -s ' \n' '  ' >"$TMP/r.txt"
grep -q "The froude rig carries an inertia trolley of 151.0 kg at the lower wire" "$TMP/r.txt"
grep -q "inertia trolley 151.009 kg carriage of 151.0 kg on level rails 1.07 m long" "$TMP/r.txt" ||
    grep -q "inertia trolley" "$TMP/r.txt"
# without the part the froude rig FAILs the dynamic check
rc=0
"$BENDRIG" check "$TMP/c47f.yaml" --set lab.inertia=none >"$TMP/none.txt" || rc=$?
[ "$rc" -eq 1 ]
grep -Eq "2-7/8 DP 6.85 +dynamic +FAIL +0\.[45][0-9]* .*rig's dynamic rise 0\.[45][0-9]* x the field's, outside 0.8-1.25 \(froude law\)" "$TMP/none.txt"
# the stock design (thesis law) about the dynamics FAILs, else WARNs statically similar only
rc=0
"$BENDRIG" check ../../designs/c47-buildup.yaml --set lab.experiment=dynamic >"$TMP/exp.txt" || rc=$?
[ "$rc" -eq 1 ]
grep -Eq "2-7/8 DP 6.85 +dynamic +FAIL +0.007818" "$TMP/exp.txt"
"$BENDRIG" check ../../designs/c47-buildup.yaml >"$TMP/stock.txt"
grep -Eq "2-7/8 DP 6.85 +dynamic +WARN +0.007818 .*statically similar only: rig's dynamic rise 0.00782 x the field's" "$TMP/stock.txt"
