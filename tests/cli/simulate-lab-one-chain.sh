# `simulate` with `chain: lab` and `verify` build the lab chain with one
# function (chainbuild_lab_blocks, issue 11/12): simulate reads 2146.20 N at
# rest on the C-47 pair with the 2-7/8 in chain (the bare chain: springs and
# wires bear no side force; Appendix D's counterweight, lower / 9.8 kg);
# verify --no-contact the same blocks under the counterweight to order,
# 128.40 kg over the transition pipe's capstan e^(0.25 x 29.08 deg) =
# 1.135386, 2144.19 N (thesis eqs. 59/63 over the blocks of `size --format
# json`, in python, as tests/unit/c47-verify-static.py does); and verify
# with the springs' and wires' contact folded into the blocks 2252.03 N
# (c47-verify-static.py, "lab as ordered"), 5.0 % more.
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
assert abs(s - 2146.20) < 0.005, s
assert abs(bare - 2144.19) < 0.005, bare
assert abs(contact - 2252.03) < 0.005, contact
PY
