# Issue 11: `bendrig design --model chord` sizes once, so the counterweight,
# springs and forces of the chosen pair agree in the summary, size.csv,
# check.txt, report.pdf and the simulated chain (the lab chain was re-sized
# with soft-string before: 146.0 kg against size.csv's 141 kg).  The chord
# numbers are thesis Appendix D's (2-3/8 DP: counterweight 141 kg, lab
# forces 1981 / 1386 N), kept as the spreadsheet's value; the counterweight
# to order is the rig model's, 121.0 kg (through the transition pipe's
# capstan 1.135); tests/unit/test-job.c pins the chain's block masses.
set -e
"$BENDRIG" design sim/c47-lab.yaml --model chord -o "$TMP/D" >"$TMP/summary"
grep -q 'recommended: 2-3/8 DP 4.85 field pipe, 3-1/2 DP 9.50 chain' "$TMP/summary"
grep -q 'counterweight to order 121.0 kg, lab stiffness 4149 N/m, forces 1980 / 1385 N' "$TMP/summary"
# size.csv has every digit: round it as the table does
awk -F, -v OFS=, '$1 == "2-3/8 DP 4.85" { for (i = 2; i < 12; i++) $i = sprintf("%.0f", $i);
    $12 = sprintf("%.2f", $12); print }' "$TMP/D/size.csv" |
    grep -q '^2-3/8 DP 4.85,92537,132296,-66313,4821,277120,1385,1980,-993,141,4149,72.18$'
grep -q '2-3/8 DP 4.85   3-1/2 DP 9.50  counterweight    PASS .*lower / g 141.4 kg' "$TMP/D/check.txt"
grep -q '2-3/8 DP 4.85   3-1/2 DP 9.50        springs    PASS  1.245e+04 N/m' "$TMP/D/check.txt"
if command -v pdftotext >/dev/null 2>&1; then
    pdftotext -layout "$TMP/D/report.pdf" "$TMP/r.txt"
    tr -s ' \n' '  ' <"$TMP/r.txt" >"$TMP/flat.txt"
    grep -q "12446 N/m, counterweight to order 121.0 kg (Appendix D's lower force / g, the spreadsheet's value: 141.4 kg)" "$TMP/flat.txt"
    grep -q 'counterweight to order *121.04 kg' "$TMP/r.txt"
    # the report's simulation is the one in simulate.csv
    s=$(sed -n 2p "$TMP/D/simulate.csv" | cut -d, -f3)
    grep -q "static HKL $(printf '%.2f' "$s") N" "$TMP/r.txt"
fi
# the simulated chain follows the sizing model: soft-string gives another chain
"$BENDRIG" design sim/c47-lab.yaml -o "$TMP/S" >/dev/null
! cmp -s "$TMP/D/simulate.csv" "$TMP/S/simulate.csv"
