# layout -o x.txt is refused (it wrote a PDF silently, issue 17 item 8) and
# leaves no file; with --format pdf the same name is written, as a PDF.
set -e
if "$BENDRIG" layout ../../designs/c47-buildup.yaml -o "$TMP/x.txt" 2>"$TMP/err"; then
    echo "layout -o x.txt succeeded"; exit 1
fi
grep -q "the drawing is pdf, svg, png or dxf" "$TMP/err"
test ! -e "$TMP/x.txt"
"$BENDRIG" layout ../../designs/c47-buildup.yaml -o "$TMP/x.txt" --format pdf
head -c 5 "$TMP/x.txt" | grep -q '%PDF-'
"$BENDRIG" layout ../../designs/c47-buildup.yaml -o "$TMP/x.SVG"
grep -q '<svg' "$TMP/x.SVG"
