# `simulate` with `chain: lab` and `verify` build the lab chain with one
# function (chainbuild_lab_blocks) from one assembly (assembly.h): the
# counterweight to order over the transition pipe's capstan, the springs' and
# wires' contact folded into the blocks.  So simulate reads at rest exactly
# what verify reads (2252.03 N on the C-47 pair with the 2-7/8 in chain), and
# both within 1 % of what the reading check says the rig reads (2249.7 N);
# verify --no-contact, the bare chain, reads 4.8 % less.  The chain with
# Appendix D's 146.0 kg and contact read 2254.19 N (tests/unit/c47-verify-static.py):
# the assembly's 128.4 kg x capstan 1.135 brings the same lower force to 0.1 %.
set -eu
P="2-3/8 DP 4.85,2-7/8 DP 6.85"
"$BENDRIG" simulate sim/c47-lab.yaml --pair "$P" --format json >"$TMP/s.json"
"$BENDRIG" verify sim/c47-lab.yaml --pair "$P" --scaling thesis --no-contact --format json \
    >"$TMP/bare.json"
"$BENDRIG" verify sim/c47-lab.yaml --pair "$P" --scaling thesis --format json >"$TMP/v.json"
"$BENDRIG" check sim/c47-lab.yaml --pair "$P" --format json >"$TMP/c.json"
python3 - "$TMP" "$P" <<'PY'
import json, sys
tmp, (field, chain) = sys.argv[1], sys.argv[2].split(",")
s = json.load(open(tmp + "/s.json"))["hkl_static"]
bare = json.load(open(tmp + "/bare.json"))["lab"]["hkl_static"]
contact = json.load(open(tmp + "/v.json"))["lab"]["hkl_static"]
pair = [p for p in json.load(open(tmp + "/c.json"))["pairs"]
        if p["pipe"] == field and p["chain"] == chain][0]
reading = [k for k in pair["checks"] if k["id"] == "reading"][0]["value"]
assert abs(s - contact) <= 1e-12 * s, (s, contact)
assert abs(s / reading - 1) < 0.01, (s, reading)
assert abs(s / 2254.19 - 1) < 0.002, s
assert 0.94 < bare / s < 0.96, (bare, s)
PY
