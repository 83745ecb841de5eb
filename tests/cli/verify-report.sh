# The main job's report answers "Does the rig reproduce the field?" (issue
# 12): the section with the overlay plots, the fidelity table of both laws
# (the froude rig with its inertia trolley, lab.inertia's default under
# froude), the rig model's predicted reading against its target, each law's
# figures against the checks' tolerances (the reading's 2 %, the dynamic
# check's 0.8-1.25), which law reproduces the field and what it costs; its
# figures are bendrig verify's.
set -eu
command -v pdftotext >/dev/null 2>&1 || exit 0
"$BENDRIG" report ../../designs/c47-buildup.yaml -o "$TMP/r.pdf"
pdftotext -layout "$TMP/r.pdf" "$TMP/r.txt"
tr -s ' \n' '  ' <"$TMP/r.txt" >"$TMP/flat.txt"
grep -q '[0-9]*\. Does the rig reproduce the field?' "$TMP/r.txt"
grep -q 'Hookload over the trip' "$TMP/r.txt"
grep -q 'Start of the trip' "$TMP/r.txt"
grep -q 'predicted upper force 2249.7 N against the target 2270.4 N (field / f), -0.92 %' "$TMP/flat.txt"
grep -Eq 'rise ratio, rig / field +1 +0.007818 +0.9876' "$TMP/r.txt"
grep -Eq 'inertia part \(trolley, flywheel at the wire\) \[kg\] +0.0 +151.0' "$TMP/r.txt"
grep -Eq 'inertia at the chain \[kg\] +316.5 +145.8 +316.5' "$TMP/r.txt"
grep -q "Under the thesis's scaling the rig's static hookload is +0.63 % off the field's (within the reading tolerance of 2 %), its peak -0.75 % (within), and its dynamic rise is 0.007818 of the field's (outside the dynamic check's 0.8-1.25): statically similar only." "$TMP/flat.txt"
grep -q "dynamic rise is 0.9876 of the field's (within the dynamic check's 0.8-1.25): statically and dynamically similar" "$TMP/flat.txt"
grep -q 'The froude rig carries an inertia trolley of 151.0 kg at the lower wire' "$TMP/flat.txt"
grep -q 'Froude scaling reproduces the field best (static +0.48 %, peak +0.46 %' "$TMP/flat.txt"
# page 1: the stock design (thesis law) is statically similar only
pdftotext -f 1 -l 1 "$TMP/r.pdf" - | tr -s ' \n' '  ' | grep -q 'The rig is statically similar only: its dynamic rise (peak - static) is 0.007818 of the field'
# the same figures as bendrig verify
"$BENDRIG" verify ../../designs/c47-buildup.yaml --scaling froude >"$TMP/v.txt"
grep -q 'ratio 0.9876 ' "$TMP/v.txt"
