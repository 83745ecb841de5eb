# A different SOURCE_DATE_EPOCH gives a different report (the date is used),
# and an invalid one is ignored rather than an error.
set -e
D=../../designs/c47-buildup.yaml
SOURCE_DATE_EPOCH=1781308800 "$BENDRIG" report $D -o "$TMP/a.pdf"
SOURCE_DATE_EPOCH=1781395200 "$BENDRIG" report $D -o "$TMP/b.pdf"
! cmp -s "$TMP/a.pdf" "$TMP/b.pdf"
pdftotext "$TMP/b.pdf" - | grep -q '2026-06-14'
SOURCE_DATE_EPOCH=yesterday "$BENDRIG" report $D -o "$TMP/c.pdf"
pdfinfo "$TMP/c.pdf" >/dev/null
