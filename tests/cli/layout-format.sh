# bendrig layout --format svg|png|pdf (issue 14): the same sheet through
# cairo's SVG, image and PDF surfaces, whatever the output's extension.  The
# SVG must be well-formed XML (xmllint), the PNG a PNG of the A4 sheet at
# 150 dpi (1754 x 1241 pixels), and a bad format a usage error with no file.
set -e
d=../../designs/c47-buildup.yaml
"$BENDRIG" layout "$d" --format svg -o "$TMP/x.svg"
xmllint --noout "$TMP/x.svg"
grep -q '<svg' "$TMP/x.svg"
"$BENDRIG" layout "$d" --format png -o "$TMP/x.png"
head -c 8 "$TMP/x.png" | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'
# PNG IHDR: width and height, big-endian, at bytes 16-23
test "$(od -An -tu1 -j16 -N8 "$TMP/x.png" | tr -s ' ' | sed 's/^ //')" = "0 0 6 218 0 0 4 217"
# --format wins over the extension; --format=F works too
"$BENDRIG" layout "$d" --format=svg -o "$TMP/sheet.pdf"
xmllint --noout "$TMP/sheet.pdf"
"$BENDRIG" layout "$d" --format pdf -o "$TMP/x.pdf"
pdfinfo "$TMP/x.pdf" | grep -q '^Pages: *1$'
# without -o: layout.FORMAT in the working directory
(cd "$TMP" && "$BENDRIG" layout "$OLDPWD/$d" --format svg && xmllint --noout layout.svg)
rc=0
"$BENDRIG" layout "$d" --format jpg -o "$TMP/x.jpg" 2>"$TMP/err" || rc=$?
test "$rc" = 2
grep -qF "bendrig: --format must be pdf, svg, png or dxf, got 'jpg'" "$TMP/err"
test ! -e "$TMP/x.jpg"
