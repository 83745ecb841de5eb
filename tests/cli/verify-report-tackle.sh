# The report's fidelity section over a movable pulley (issue 11/12): the
# review's ISCWSA No. 2 design hangs its counterweight to order, 420.5 kg
# (the rig model's, through the transition pipe's capstan; Appendix D's
# lower force / g over the pulley would be 541.6 kg), over a movable pulley,
# which the chain feels as 4 x 420.5 = 1682.0 kg (more than the 1158.9 kg
# the string below scales to); the table gains the inertia row, and the
# figures are bendrig verify's.
set -eu
command -v pdftotext >/dev/null 2>&1 || exit 0
D=review/iscwsa2-buildup.yaml
"$BENDRIG" report $D -o "$TMP/r.pdf"
pdftotext -layout "$TMP/r.pdf" "$TMP/r.txt"
tr -s ' \n' '  ' <"$TMP/r.txt" >"$TMP/flat.txt"
grep -Eq 'counterweight \[kg\] +420.5 +420.5 +1158.9' "$TMP/r.txt"
grep -Eq 'inertia at the chain \[kg\] +1682.0 +1682.0 +1158.9' "$TMP/r.txt"
"$BENDRIG" verify $D --scaling froude >"$TMP/v.txt"
grep -q "counterweight: 420.5 kg hanging over a rigging of mechanical advantage MA 2 (the one to order" "$TMP/v.txt"
grep -q "inertia at the chain's lower end: 1682.0 kg (MA^2 x the hanging mass)" "$TMP/v.txt"
grep -q 'ratio 1.28 ' "$TMP/v.txt"
