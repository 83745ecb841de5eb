# `simulate` with `chain: lab` runs the rig as built (the assembly: the counterweight to
# order over the transition pipe's capstan, the springs' and wires' contact with the
# casing), so at steady state it reads what `check`'s reading check says the rig reads,
# within 1 % (the bare chain read 2146 N against the rig model's 2250 N, -4.6 %).
set -eu
"$BENDRIG" check sim/c47-lab.yaml --format json >"$TMP/check.json"
"$BENDRIG" simulate sim/c47-lab.yaml >"$TMP/sim.csv"
python3 - "$TMP/check.json" "$TMP/sim.csv" <<'PY'
import csv, json, sys
c = json.load(open(sys.argv[1]))
best = c["best"]
pair = [p for p in c["pairs"] if p["pipe"] == best["pipe"] and p["chain"] == best["chain"]][0]
reading = [k for k in pair["checks"] if k["id"] == "reading"][0]["value"]
bill = {b["part"]: b["quantity"] for b in c["bill"]}
rows = list(csv.reader(open(sys.argv[2])))
hkl = float(rows[-1][2])  # the last sample: pulled at the lab trip velocity, steady
gap = hkl / reading - 1
print("reading check %.1f N, simulated %.1f N (%+.2f %%), counterweight to order %.2f kg"
      % (reading, hkl, 100 * gap, bill["counterweight to order"]))
if abs(gap) > 0.01:
    sys.exit("FAIL: simulated %.1f N is not within 1 %% of the reading check's %.1f N"
             % (hkl, reading))
PY
