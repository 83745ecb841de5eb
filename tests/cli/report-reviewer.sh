# The report a reviewer can trust (issue 14), read back with pdftotext:
# - the checks table of either report prints no "rad" (angles in degrees);
# - a report where pairs fail never says "no FAIL";
# - the Volve-like long survey (126 stations, a 15-row section) has one
#   appendix page, and its full survey is in report-survey.csv beside it.
set -e
for d in ../../designs/c47-buildup.yaml render/volve-f12.yaml; do
    n=$(basename "$d" .yaml)
    "$BENDRIG" report "$d" -o "$TMP/$n.pdf"
    pdftotext -layout "$TMP/$n.pdf" "$TMP/$n.txt"
    sed -n '/^Checks of the recommended pair/,/^Similarity of the/p' "$TMP/$n.txt" >"$TMP/$n.checks"
    test -s "$TMP/$n.checks"
    if grep -qw rad "$TMP/$n.checks"; then echo "$n: rad in the checks table"; exit 1; fi
    if grep -qF 'no FAIL' "$TMP/$n.txt"; then echo "$n: says no FAIL"; exit 1; fi
    grep -qE '^[[:space:]]*[0-9]+ of [0-9]+ \(field pipe, chain pipe\) pairs pass \(fail no check\)' "$TMP/$n.txt"
done
# C-47: the pairs that do not pass are counted as failing (N of M pass, M - N fail).
line=$(tr '\n' ' ' <"$TMP/c47-buildup.txt" | grep -oE '[0-9]+ of [0-9]+ \(field pipe, chain pipe\) pairs pass \(fail no check\), [0-9]+ of them with a warning \(WARN in the table below\); [0-9]+ pairs? fails? ')
set -- $(echo "$line" | grep -oE '[0-9]+')
test "$4" -eq $(($2 - $1))
test "$4" -gt 0
# Volve-like: one appendix page of the section's rows, the survey beside it.
pages=$(pdfinfo "$TMP/volve-f12.pdf" | sed -n 's/^Pages: *//p')
first=$(for p in $(seq 1 "$pages"); do
    pdftotext -f "$p" -l "$p" "$TMP/volve-f12.pdf" - | grep -q '^Appendix: section stations' && echo "$p"
done | head -n 1)
test -n "$first"
test $((pages - first + 1)) -le 1
csv="$TMP/volve-f12-survey.csv"
test "$(head -n 1 "$csv")" = "MD [m],Inc [deg],Azi [deg],TVD [m],North [m],East [m],DLS [deg/30m],in section"
# 126 stations (render/volve-f12-survey.csv), 14 of them inside MD 2650-3030 m (python: count of md in [2650, 3030])
test "$(tail -n +2 "$csv" | wc -l)" -eq 126
test "$(grep -c ',1$' "$csv")" -eq 14
# the appendix names the file itself, no placeholder
tr '\n' ' ' <"$TMP/volve-f12.txt" | grep -qF "All 126 stations of the survey with their trajectory are in volve-f12-survey.csv, the CSV file beside this report."
if grep -q NAME "$TMP/volve-f12.txt"; then echo "placeholder NAME in the report"; exit 1; fi
