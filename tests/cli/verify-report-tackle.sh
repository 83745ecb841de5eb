# The report's fidelity section over a movable pulley (issue 11/12): the
# review's ISCWSA No. 2 design hangs the counterweight to order, 420.5 kg
# (the rig model's, over the transition pipe's capstan 1.288), over a
# movable pulley, which the chain feels as capstan x MA^2 = 5.15 times:
# 2166.3 kg, more than the 1158.9 kg the string below scales to, so the
# froude rise is raised, not limited, and no inertia part is added; the
# table has the inertia rows, the sentence names both masses, and the
# figures are bendrig verify's.
set -eu
command -v pdftotext >/dev/null 2>&1 || exit 0
D=review/iscwsa2-buildup.yaml
"$BENDRIG" report $D -o "$TMP/r.pdf"
pdftotext -layout "$TMP/r.pdf" "$TMP/r.txt"
tr -s ' \n' '  ' <"$TMP/r.txt" >"$TMP/flat.txt"
grep -Eq 'counterweight \[kg\] +420.5 +420.5' "$TMP/r.txt"
grep -Eq 'inertia at the chain \[kg\] +1158.9 +2166.3 +2166.3' "$TMP/r.txt"
grep -q "raised by the counterweight's inertia: 2166.3 kg at the chain's lower end (420.5 kg hanging over a rigging of mechanical advantage 2 and the transition pipe's capstan 1.288, which the chain feels 5.15 times), where the string below scales to 1158.9 kg" "$TMP/flat.txt"
"$BENDRIG" verify $D --scaling froude >"$TMP/v.txt"
grep -q "counterweight: 420.5 kg hanging (to order) over a rigging of MA 2 and the transition pipe's capstan 1.288" "$TMP/v.txt"
grep -q "inertia at the chain's lower end: 2166.3 kg (the string below / f: 1158.9 kg)" "$TMP/v.txt"
grep -q 'ratio 1.604 ' "$TMP/v.txt" # 1.611 before the ropes' stiffness was taken at their drawn length
