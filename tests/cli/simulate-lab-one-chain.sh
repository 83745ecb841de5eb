# `simulate` with `chain: lab` and `verify` build the lab chain with one
# function (chainbuild_lab_blocks, issue 11/12): verify --no-contact reads
# at rest exactly what simulate reads, 2146.20 N on the C-47 pair with the
# 2-7/8 in chain (the bare chain: springs and wires bear no side force), and
# verify with the springs' and wires' contact folded into the blocks 2254.19
# N (tests/unit/c47-verify-static.py), 5.0 % more.
set -eu
P="2-3/8 DP 4.85,2-7/8 DP 6.85"
"$BENDRIG" simulate sim/c47-lab.yaml --pair "$P" --format json >"$TMP/s.json"
"$BENDRIG" verify sim/c47-lab.yaml --pair "$P" --scaling thesis --no-contact --format json \
    >"$TMP/bare.json"
"$BENDRIG" verify sim/c47-lab.yaml --pair "$P" --scaling thesis --format json >"$TMP/v.json"
python3 - "$TMP" <<'PY'
import json, sys
tmp = sys.argv[1]
s = json.load(open(tmp + "/s.json"))["hkl_static"]
bare = json.load(open(tmp + "/bare.json"))["lab"]["hkl_static"]
contact = json.load(open(tmp + "/v.json"))["lab"]["hkl_static"]
assert abs(s - bare) <= 1e-12 * s, (s, bare)
assert abs(s - 2146.20) < 0.005, s
assert abs(contact - 2254.19) < 0.005, contact
PY
