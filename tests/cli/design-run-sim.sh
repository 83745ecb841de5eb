# A design with a simulation block: the job also writes simulate.csv (as
# `bendrig simulate` prints it), and the report gains the dynamic
# simulation section with the hookload and the block motion.
set -e
"$BENDRIG" design render/c47-sim.yaml -o "$TMP/out" >"$TMP/stdout"
test "$(ls -A "$TMP/out" | wc -l)" -eq 11 # with report-survey.csv (issue 14), hkl.csv (12), size-equiv/chains.csv, size.xlsx (15)
"$BENDRIG" simulate render/c47-sim.yaml --format csv | cmp - "$TMP/out/simulate.csv"
grep -q "$TMP/out/simulate.csv" "$TMP/stdout"
pdftotext -layout "$TMP/out/report.pdf" "$TMP/r.txt"
grep -q '7. Dynamic simulation' "$TMP/r.txt"
grep -q 'Block displacements' "$TMP/r.txt"
grep -q 'Block velocities' "$TMP/r.txt"
grep -q 'HKL \[N\]' "$TMP/r.txt"
