# bendrig simulate with `chain: lab` (issue 5): the best passing pair of
# bendrig check for the C-47 design is the 2-3/8 in string with a 3-1/2 in
# chain of 4 blocks; with the counterweight as the deepest block that is 5
# blocks.  The static HKL lies between the counterweight's pull (the lab
# lower force, 1430 N) and the sized lab upper force (2270 N, soft-string).
set -e
"$BENDRIG" simulate sim/c47-lab.yaml --format json >"$TMP/lab.json"
n=$(sed 's/.*"displacement":\[//; s/\].*//' "$TMP/lab.json" | tr ',' '\n' | wc -l)
test "$n" -eq 5
s=$(sed 's/.*"hkl_static":\([^,]*\),.*/\1/' "$TMP/lab.json")
awk -v s="$s" 'BEGIN { exit !(s > 1430 && s < 2270) }'
# the block travels 0.5 * 0.0005 * 3^2 + 0.0015 * 17 = 27.75 mm
t=$(sed 's/.*"travel":\([^,]*\),.*/\1/' "$TMP/lab.json")
awk -v t="$t" 'BEGIN { exit !(t > 0.0277499 && t < 0.0277501) }'
