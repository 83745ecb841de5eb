# report.monte_carlo (issue 16) refuses what it cannot run before any sample
# runs, and leaves no report: a study over the simulation budget (10000
# C-47 samples at about 7e6 block-steps each, the design's own
# verification, rk8pd on the undamped field string, is 7e10 > 1e9;
# --budget raises it), and a sampled key the
# design refuses at the distribution's mean.  A refused draw only drops its
# sample: the report says how many and why (normal(0.25, 0.2), seed 3: 2 of
# 20 frictions drawn below 0, as sweep-refused-draws finds for the same
# draws).
set -eu
D=../../designs/c47-buildup.yaml
rc=0
"$BENDRIG" report $D -o "$TMP/r.pdf" --set 'report.monte_carlo.sample.field.friction=normal(0.25,0.03)' \
    --set report.monte_carlo.samples=10000 2>"$TMP/err" || rc=$?
[ "$rc" -eq 3 ]
[ ! -e "$TMP/r.pdf" ]
grep -q "^bendrig: --set report.monte_carlo.samples=10000: error: report.monte_carlo: 10000 samples would cost about [0-9.]*e+10 block-steps (each sample is sized, checked and verified: [0-9.]*e+06 block-steps, what the design's own verification took), over the budget of 1e+09; take fewer samples, or raise the budget with --budget N$" "$TMP/err"
rc=0
# (20 samples: the default 200 would be over the budget first, 1.4e9 block-steps)
"$BENDRIG" report $D -o "$TMP/r.pdf" --set 'report.monte_carlo.sample.field.frction=normal(0.25,0.03)' \
    --set report.monte_carlo.samples=20 2>"$TMP/err" || rc=$?
[ "$rc" -eq 3 ]
[ ! -e "$TMP/r.pdf" ]
grep -qx "bendrig: --set report.monte_carlo.sample.field.frction=normal(0.25,0.03) (mean 0.25): error: unknown key 'frction' in field (did you mean 'friction'?)" "$TMP/err"
"$BENDRIG" report $D -o "$TMP/r.pdf" --set 'report.monte_carlo.sample.field.friction=normal(0.25,0.2)' \
    --set report.monte_carlo.samples=20 --set report.monte_carlo.seed=3
pdftotext "$TMP/r.pdf" - | tr '\n' ' ' >"$TMP/r.txt"
grep -q "in [0-9]* of the 18 samples that ran" "$TMP/r.txt"
grep -q "2 samples did not run: the design refuses the values drawn for them (sample 8: friction must be between 0 and 1, got '-0.1721827329'); they are left out." "$TMP/r.txt"
