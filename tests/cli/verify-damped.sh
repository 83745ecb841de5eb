# verify uses the design's damping (issue 28 item 4): the simulation
# block's one number on every field block (74: 73 joints and the string
# below), and the lab's the field total / the law's damping factor shared by
# its 6 blocks: 1000 x 74 / 66.8 / 6 = 184.631 N*s/m (thesis) and
# 1000 x 74 / sqrt(66.8) / 6 = 1509.01 N*s/m (froude), stated in the output;
# the damped froude rig with its inertia trolley keeps the rise ratio within
# 0.8-1.25; --undamped drops it.
set -eu
D=../bench/c47-field-300s.yaml
"$BENDRIG" verify $D >"$TMP/v.txt"
python3 - "$TMP/v.txt" <<'PY'
import math, re, sys
t = open(sys.argv[1]).read()
d = [tuple(map(float, m)) for m in re.findall(r"damping: field ([0-9.]+) N\*s/m per block, lab ([0-9.]+) N\*s/m per block", t)]
want = [1000 * 74 / 66.8 / 6, 1000 * 74 / math.sqrt(66.8) / 6]
assert len(d) == 2 and all(a == 1000 for a, _ in d), d
assert all(abs(b - w) < 5e-4 * w for (_, b), w in zip(d, want)), (d, want)
r = [float(x) for x in re.findall(r"ratio ([0-9.]+) \(", t)]
assert len(r) == 2 and r[0] < 0.05 and 0.8 <= r[1] <= 1.25, r
print("lab damping", [b for _, b in d], "want", want, "rise ratios", r)
PY
"$BENDRIG" verify $D --undamped --scaling froude | grep -q "damping: field 0 N\*s/m per block, lab 0 N\*s/m per block (the field's total / the law's damping factor): undamped"
