# The broomstick as a plot (issue 16): PDF by the file's extension, SVG and
# PNG by --format, with a rig log overlaid; a failed run leaves no file.
set -e
d=../../designs/c47-buildup.yaml
"$BENDRIG" broomstick $d --joint 100m --log broom/trip.csv -o "$TMP/b.pdf"
pdftotext "$TMP/b.pdf" "$TMP/b.txt"
grep -qF 'Broomstick: Gullfaks C-47 build-up, 10 m bent pipe, 2-3/8 DP 4.85' "$TMP/b.txt"
grep -qF 'measured (rig log)' "$TMP/b.txt"
grep -qF 'design, mu 0.25' "$TMP/b.txt"
grep -qF 'overpull margin 228 kN' "$TMP/b.txt"
test "$(pdfinfo "$TMP/b.pdf" | sed -n 's/^Pages: *//p')" -eq 1
"$BENDRIG" broomstick $d --joint 100m --format svg -o "$TMP/b.out"
grep -q '<svg' "$TMP/b.out"
"$BENDRIG" broomstick $d --joint 100m --format png -o "$TMP/b.png"
test "$(head -c 4 "$TMP/b.png" | tail -c 3)" = PNG
if "$BENDRIG" broomstick $d --log broom/bad-trip.csv -o "$TMP/c.pdf" 2>/dev/null; then exit 1; fi
test ! -e "$TMP/c.pdf"
