# The rig sheet's title block holds the whole design name, up to 120
# characters (issue 14): wrapped and shrunk, never cut.  The name is read
# back from the PDF with pdftotext, lines joined.
set -e
name="Volve F-12 build section MD 2650-3030 m, 5 in string, 10 m lab bent pipe with the thesis chain and counterweight, rev B2"
test "${#name}" -eq 120
cp ../../designs/c47-buildup-survey.csv "$TMP/"
sed "s|^name: .*|name: $name|" ../../designs/c47-buildup.yaml >"$TMP/long.yaml"
"$BENDRIG" layout "$TMP/long.yaml" -o "$TMP/l.pdf"
pdftotext -raw "$TMP/l.pdf" "$TMP/l.txt"
tr '\n' ' ' <"$TMP/l.txt" | sed 's/  */ /g' >"$TMP/joined.txt"
grep -qF "$name" "$TMP/joined.txt" || { echo "title cut:"; grep -F "Volve" "$TMP/l.txt"; exit 1; }
