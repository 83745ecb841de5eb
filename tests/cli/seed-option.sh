# --seed N on simulate and fit (issue 16): the option seeds the stochastic
# friction term exactly as the design's friction.stochastic.seed does (same
# HKL as --set of that key), another seed gives another HKL, and fit
# --synthesize repeats with the same seed.
set -e
"$BENDRIG" simulate sim/stochastic.yaml --seed 7 >"$TMP/a.csv"
"$BENDRIG" simulate sim/stochastic.yaml --set simulation.friction.stochastic.seed=7 >"$TMP/b.csv"
cmp "$TMP/a.csv" "$TMP/b.csv"
"$BENDRIG" simulate sim/stochastic.yaml --seed 42 >"$TMP/c.csv"
"$BENDRIG" simulate sim/stochastic.yaml >"$TMP/d.csv"
cmp "$TMP/c.csv" "$TMP/d.csv"
if cmp -s "$TMP/a.csv" "$TMP/c.csv"; then exit 1; fi
"$BENDRIG" simulate sim/stochastic.yaml --seed=2147483647 >/dev/null
"$BENDRIG" fit sim/measured.yaml --synthesize "$TMP/s1.csv" --noise 0.01 --seed 3
"$BENDRIG" fit sim/measured.yaml --synthesize "$TMP/s2.csv" --noise 0.01 --seed 3
cmp "$TMP/s1.csv" "$TMP/s2.csv"
"$BENDRIG" fit sim/measured.yaml --synthesize "$TMP/s3.csv" --noise 0.01 --seed 4
if cmp -s "$TMP/s1.csv" "$TMP/s3.csv"; then exit 1; fi
