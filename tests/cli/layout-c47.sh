# The C-47 rig drawing as PDF, PNG and SVG (format by extension): one A4
# landscape page with the parts list, title block and scale, and no
# temporary file left behind.
set -e
"$BENDRIG" layout ../../designs/c47-buildup.yaml -o "$TMP/layout.pdf"
pdfinfo "$TMP/layout.pdf" >"$TMP/info"
grep -q '^Pages: *1$' "$TMP/info"
grep -q '^Page size: *841.89 x 595.276 pts' "$TMP/info"
grep -q '^Title: *Rig layout: Gullfaks C-47 build-up, 10 m bent pipe$' "$TMP/info"
pdftotext -layout "$TMP/layout.pdf" "$TMP/layout.txt"
for word in 'Parts list' 'Bent pipe' 'Transition pipe' 'Horizontal pipe' 'Mass-spring chain' \
    'Winch & motor' 'Scaffold for the mass' 'Length factor field/lab 66.8' 'Scale 1:' \
    'overall length' 'OD 127.0 / ID 121.4 mm'; do
    grep -qF "$word" "$TMP/layout.txt" || { echo "missing: $word"; exit 1; }
done
# Circulation parts only when asked for; else listed as not fitted, so the
# part numbers run 1-20 without a gap (issue 14).
grep -qE '16 +Mud pump +not fitted' "$TMP/layout.txt"
"$BENDRIG" layout ../../designs/c47-buildup.yaml --circulation -o "$TMP/circ.pdf"
pdftotext "$TMP/circ.pdf" - | grep -qF 'Mud pump'
if pdftotext "$TMP/circ.pdf" - | grep -qF 'not fitted'; then exit 1; fi
"$BENDRIG" layout ../../designs/c47-buildup.yaml -o "$TMP/layout.png"
head -c 8 "$TMP/layout.png" | od -An -c | grep -q 'P   N   G'
"$BENDRIG" layout ../../designs/c47-buildup.yaml -o "$TMP/layout.svg"
grep -q '<svg' "$TMP/layout.svg"
test -z "$(ls "$TMP" | grep tmp)"
