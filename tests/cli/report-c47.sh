# The C-47 report: at least 6 pages, every candidate's lab stiffness and
# counterweight (as `bendrig size` prints them), the factor and the
# recommended pair in its text, an outline and metadata; the same input with
# SOURCE_DATE_EPOCH gives a byte-identical PDF.
set -e
D=../../designs/c47-buildup.yaml
# (the same name in two directories: the appendix names the survey CSV beside it)
mkdir -p "$TMP/b"
SOURCE_DATE_EPOCH=1781308800 "$BENDRIG" report $D -o "$TMP/a.pdf"
SOURCE_DATE_EPOCH=1781308800 "$BENDRIG" report $D -o "$TMP/b/a.pdf"
cmp "$TMP/a.pdf" "$TMP/b/a.pdf"
pdfinfo "$TMP/a.pdf" >"$TMP/info"
pages=$(sed -n 's/^Pages: *//p' "$TMP/info")
test "$pages" -ge 6
# 1781308800 s = 2026-06-13 00:00:00 UTC (date -u -d @1781308800)
grep -q '^CreationDate: .*Jun 13 00:00:00 2026' "$TMP/info"
grep -q '^Title: *Rig design report: Gullfaks C-47' "$TMP/info"
grep -aq '/Outlines' "$TMP/a.pdf"
pdftotext -layout "$TMP/a.pdf" "$TMP/a.txt"
grep -q 'Scale factor (field / lab length) *66.8' "$TMP/a.txt"
# Counterweight [kg] and K lab [N/m] of every candidate from `bendrig size` (columns 10, 11).
"$BENDRIG" size $D --format csv | tail -n +2 >"$TMP/size.csv"
test "$(wc -l <"$TMP/size.csv")" -eq 5
while IFS=, read -r pipe f1 f2 f3 w k l1 l2 l3 cw klab lw; do
    grep -qF "$pipe" "$TMP/a.txt"
    cw=$(printf '%.0f' "$cw") klab=$(printf '%.0f' "$klab") # the CSV has every digit
    grep -Eq "(^|[^0-9.])$cw([^0-9.]|$)" "$TMP/a.txt" || { echo "counterweight $cw of $pipe missing"; exit 1; }
    grep -Eq "(^|[^0-9.])$klab([^0-9.]|$)" "$TMP/a.txt" || { echo "stiffness $klab of $pipe missing"; exit 1; }
done <"$TMP/size.csv"
# The recommended pair is the checks' best pair.
best=$("$BENDRIG" check $D --format json | sed -n 's/.*"best":{"pipe":"\([^"]*\)","chain":"\([^"]*\)"}.*/\1 field pipe with a \2 chain/p')
test -n "$best"
tr '\n' ' ' <"$TMP/a.txt" | tr -s ' ' | grep -qF "$best"
for s in '1. Summary' '2. Field trajectory' '3. Lab profile and chain' '4. Sizing' \
    '5. Static forces' '6. Checks, similarity and bill of materials' 'Appendix: section stations'; do
    grep -qF "$s" "$TMP/a.txt" || { echo "missing section: $s"; exit 1; }
done
