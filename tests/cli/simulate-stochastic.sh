# bendrig simulate with the eq. (9) stochastic friction term (issue 5): the
# same seed repeats exactly, another seed gives another HKL, amplitude 0 is
# the smooth run.
set -e
"$BENDRIG" simulate sim/stochastic.yaml >"$TMP/a.csv"
"$BENDRIG" simulate sim/stochastic.yaml >"$TMP/b.csv"
cmp "$TMP/a.csv" "$TMP/b.csv"
sed 's/seed: 42/seed: 43/' sim/stochastic.yaml >"$TMP/s43.yaml"
"$BENDRIG" simulate "$TMP/s43.yaml" >"$TMP/c.csv"
if cmp -s "$TMP/a.csv" "$TMP/c.csv"; then exit 1; fi
sed 's/amplitude: 0.02/amplitude: 0/' sim/stochastic.yaml >"$TMP/s0.yaml"
"$BENDRIG" simulate "$TMP/s0.yaml" >"$TMP/d.csv"
if cmp -s "$TMP/a.csv" "$TMP/d.csv"; then exit 1; fi
