# The report's Monte Carlo section (issue 16): report.monte_carlo draws the
# C-47 field friction from normal(0.25, 0.03) and the main job sizes, checks
# and verifies each sample with the design's pair held.  tests/unit/mc-report.py
# checks, against numbers not computed by the study:
#  - mc.csv's samples are what `bendrig sweep --sample ... --verify --pair`
#    gives for the same seed (draws, lab upper force, fidelity per law, pass);
#  - the report's table (mean, SD, 5/50/95 % quantiles, the pass count) is
#    python's statistics of mc.csv (linear quantiles between order
#    statistics, index (n - 1) p);
#  - closed form: the upper force is nearly linear in friction over 3 SD, so
#    its SD is |F'| x SD(drawn mu) (within 2.5 %: the capstan's curvature),
#    and the SD and mean are those of the Taylor series F(0.25) +
#    F' (mu - 0.25) + F''/2 (mu - 0.25)^2 over the same draws (within 0.5 %
#    and 0.05 %), F' and F'' the central differences of `bendrig size` at
#    mu = 0.24, 0.25, 0.26;
#  - the design's values (the column, the mark in the histogram) are size's
#    upper force at mu = 0.25 and verify's peak and rms errors.
set -eu
D=../../designs/c47-buildup.yaml
MC="--set report.monte_carlo.sample.field.friction=normal(0.25,0.03) --set report.monte_carlo.samples=40 --set report.monte_carlo.seed=7"
# shellcheck disable=SC2086
"$BENDRIG" design $D -o "$TMP/out" $MC >"$TMP/summary.txt"
grep -q '^monte carlo: 40 samples, lab upper force [0-9]* to [0-9]* N (5 to 95 %), the pair passes in [0-9]* of 40$' "$TMP/summary.txt"
pdftotext -layout "$TMP/out/report.pdf" "$TMP/report.txt"
"$BENDRIG" sweep $D --sample 'field.friction=normal(0.25,0.03)' --samples 40 --seed 7 --verify \
    --pair '2-3/8 DP 4.85,2-7/8 DP 6.85' >"$TMP/sweep.jsonl"
"$BENDRIG" verify $D --format json >"$TMP/verify.jsonl"
for mu in 0.24 0.25 0.26; do
    "$BENDRIG" size $D --set field.friction=$mu --format json >"$TMP/size$mu.json"
done
python3 "$srcdir/tests/unit/mc-report.py" "$TMP"
