# What a fresh user's review found in the report, the rig sheet and its DXF
# (review, session 4):
#  - the report is a PDF: `report -o x.txt`, `-o x.png` and `-o x.svg` wrote
#    a PDF named .txt, or all pages drawn over each other in one image (exit
#    0); now each is refused (exit 2) and nothing is written, not even the
#    survey CSV beside it; `-o X.PDF` is a PDF, and its CSV is X-survey.csv;
#  - the rig sheet's (and the DXF's) part 11 gives the counterweight to order,
#    the bill's (bendrig check: rig model, transition-pipe capstan), and no
#    second figure (Appendix D's lower force / g is the spreadsheet's, not a part);
#  - a DXF of a failing pair says FAIL, as the PDF sheet does; a passing one
#    does not;
#  - page 1 and the broomstick (p8) give a cased / open friction as such, not
#    the section top's alone.
set -e
d=../../designs/c47-buildup.yaml
for o in x.txt x.png x.svg; do
    rc=0
    "$BENDRIG" report "$d" -o "$TMP/$o" 2>"$TMP/err" || rc=$?
    test "$rc" = 2
    grep -qF "$TMP/$o: error: the report is a PDF: name the file .pdf" "$TMP/err"
    test ! -e "$TMP/$o"
    test ! -e "$TMP/$o-survey.csv"
done
"$BENDRIG" report "$d" -o "$TMP/R.PDF"
pdfinfo "$TMP/R.PDF" | grep -q '^Pages: *[0-9]'
test -s "$TMP/R-survey.csv"
# part 11 = the bill's "to order" figure, alone (C-47's recommended pair)
"$BENDRIG" check "$d" --format csv --table checks >"$TMP/checks.csv"
order=$(awk -F, '$1 == "2-3/8 DP 4.85" && $2 == "2-7/8 DP 6.85" && $3 == "counterweight" {
    printf "%.1f", $5 }' "$TMP/checks.csv")
test -n "$order"
"$BENDRIG" layout "$d" -o "$TMP/c.pdf"
pdftotext -layout "$TMP/c.pdf" - | tr '\n' ' ' | tr -s ' ' >"$TMP/c.txt"
grep -qF "$order kg to order" "$TMP/c.txt"
if grep -qF "146.0 kg" "$TMP/c.txt"; then echo "the sheet names a second counterweight"; exit 1; fi
"$BENDRIG" layout "$d" --format dxf -o "$TMP/c.dxf"
grep -qF "11  Mass block (counterweight): $order kg to order" "$TMP/c.dxf"
if grep -qF FAIL "$TMP/c.dxf"; then echo "C-47 DXF says FAIL"; exit 1; fi
"$BENDRIG" layout render/volve-f12.yaml -o "$TMP/v.dxf"
grep -qF 'FAIL (inside, high-side): the drawn pair does not pass its checks; not for building' \
    "$TMP/v.dxf"
# cased 0.20 above MD 1000 m, open 0.30 below: the section (740.5-1408.5 m) middle is open
sed -e 's|^survey: .*|survey: { file: ../../designs/c47-buildup-survey.csv }|' \
    -e 's|^  friction: 0.25|  friction: { cased: 0.20, open: 0.30, shoe: 1000 m }|' "$d" >"$TMP/cf.yaml"
grep -qF 'shoe: 1000 m' "$TMP/cf.yaml"
"$BENDRIG" report - -o "$TMP/cf.pdf" <"$TMP/cf.yaml"
pdftotext -f 1 -l 1 -layout "$TMP/cf.pdf" - | tr -s ' ' |
    grep -qF 'Friction, buoyancy factor 0.300 (section; 0.200 cased above MD 1000.0 m, 0.300 open below), 0.88506'
"$BENDRIG" report "$d" -o "$TMP/c-report.pdf"
pdftotext -f 1 -l 1 -layout "$TMP/c-report.pdf" - | tr -s ' ' | grep -qF 'Friction, buoyancy factor 0.250, 0.88506'
# the broomstick's design curve is labelled with both frictions (its curve uses both)
pdftotext "$TMP/cf.pdf" - | tr '\n' ' ' | tr -s ' ' | grep -qF "design's friction (0.20 cased / 0.30 open)"
pdftotext "$TMP/cf.pdf" - | grep -qF 'design, mu 0.20 cased / 0.30 open'
pdftotext "$TMP/c-report.pdf" - | grep -qF 'design, mu 0.25'
