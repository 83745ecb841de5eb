# The report's fidelity section over a movable pulley (issue 11/12): the
# review's ISCWSA No. 2 design hangs 10626 N / (2 x 9.81) = 541.6 kg over
# a movable pulley, which the chain feels as 4 x 541.6 = 2166.3 kg (more
# than the 1158.9 kg the string below scales to, so the froude rise is
# raised, not limited); the table gains the inertia row, the sentence names
# both masses, and the figures are bendrig verify's.
set -eu
command -v pdftotext >/dev/null 2>&1 || exit 0
D=review/iscwsa2-buildup.yaml
"$BENDRIG" report $D -o "$TMP/r.pdf"
pdftotext -layout "$TMP/r.pdf" "$TMP/r.txt"
tr -s ' \n' '  ' <"$TMP/r.txt" >"$TMP/flat.txt"
grep -Eq 'counterweight \[kg\] +541.6 +541.6 +1158.9' "$TMP/r.txt"
grep -Eq 'inertia at the chain \[kg\] +2166.3 +2166.3 +1158.9' "$TMP/r.txt"
grep -q "raised by the counterweight's inertia: 2166.3 kg at the chain's lower end (541.6 kg hanging over a rigging of mechanical advantage 2, which the chain feels 4 times), where the string below scales to 1158.9 kg" "$TMP/flat.txt"
"$BENDRIG" verify $D --scaling froude >"$TMP/v.txt"
grep -q "counterweight: 541.6 kg hanging over a rigging of mechanical advantage MA 2" "$TMP/v.txt"
grep -q "inertia at the chain's lower end: 2166.3 kg (MA^2 x the hanging mass)" "$TMP/v.txt"
grep -q 'ratio 1.604 ' "$TMP/v.txt"
