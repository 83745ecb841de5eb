# The main job's report answers "Does the rig reproduce the field?" (issue
# 12): the section with the overlay plots, the fidelity table of both laws
# and the froude trolley, the rig model's predicted reading against its
# target, which law reproduces the field and what it costs; its figures are
# bendrig verify's.
set -eu
command -v pdftotext >/dev/null 2>&1 || exit 0
"$BENDRIG" report ../../designs/c47-buildup.yaml -o "$TMP/r.pdf"
pdftotext -layout "$TMP/r.pdf" "$TMP/r.txt"
tr -s ' \n' '  ' <"$TMP/r.txt" >"$TMP/flat.txt"
grep -q '[0-9]*\. Does the rig reproduce the field?' "$TMP/r.txt"
grep -q 'Hookload over the trip' "$TMP/r.txt"
grep -q 'Start of the trip' "$TMP/r.txt"
grep -q 'predicted upper force 2249.7 N against the target 2270.4 N (field / f), -0.92 %' "$TMP/flat.txt"
grep -Eq 'rise ratio, rig / field +1 +0.007351 +0.4807 +0.9822' "$TMP/r.txt"
grep -q 'Froude scaling reproduces the field best (static +0.30 %, peak -0.42 %' "$TMP/flat.txt"
grep -q 'its rise ratio is 0.007351, 99.3 % away from 1' "$TMP/flat.txt"
grep -q 'limited by the counterweight.s inertia: 127.7 kg hanging' "$TMP/flat.txt"
# the rig hangs its counterweight to order (the froude sizing's assembly), not lower / g
# the same figures as bendrig verify
"$BENDRIG" verify ../../designs/c47-buildup.yaml --scaling froude >"$TMP/v.txt"
grep -q 'ratio 0.4807 ' "$TMP/v.txt"
