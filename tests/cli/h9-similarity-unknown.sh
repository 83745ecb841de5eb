# A similarity ratio whose input is missing (no field.trip: the time scale)
# reads "unknown" in the report, not "distorted" (check.h: kept = 0, ratio NaN).
set -e
"$BENDRIG" report h9/no-trip.yaml -o "$TMP/r.pdf"
pdftotext -layout "$TMP/r.pdf" "$TMP/r.txt"
grep -Eq 'time scale: trip distance / velocity.* - +unknown +not known' "$TMP/r.txt"
if grep -E 'time scale: trip distance' "$TMP/r.txt" | grep -q distorted; then exit 1; fi
# The worked example has every input: its time scale is kept.
"$BENDRIG" report ../../designs/c47-buildup.yaml -o "$TMP/c.pdf"
pdftotext -layout "$TMP/c.pdf" - | grep -Eq 'time scale: trip distance / velocity.* kept'
