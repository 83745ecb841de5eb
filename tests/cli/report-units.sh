# The report and the rig sheet read as text (pdftotext), on C-47 (passes with
# warnings) and on a failing public Volve design:
# - no placeholder: no NAME / TODO / XXX, the appendix names the real CSV;
# - one length unit per kind: diameters, clearances, gaps, drift, wire,
#   coil and rope diameters in mm, never in m ("OD 0.0730 m");
# - every number a named quantity shows has its unit ("drift 118.2" bare is
#   the layout's old label);
# - the checks table's value and limit cells carry units, the rating's limit
#   is the limit applied (pipe rating / 1.5, as its detail says);
# - page 1's verdict counts the warnings the checks table shows;
# - "fit" on p4 (the chain layout) is the fit check's verdict of p6.
set -eu
mkdir -p "$TMP/c47" "$TMP/volve"
"$BENDRIG" design ../../designs/c47-buildup.yaml -o "$TMP/c47" >/dev/null
"$BENDRIG" design design/volve-no-pass.yaml -o "$TMP/volve" >/dev/null || test $? -eq 1
for n in c47 volve; do
    for f in report layout; do
        pdftotext -layout "$TMP/$n/$f.pdf" "$TMP/$n/$f.txt"
        txt="$TMP/$n/$f.txt"
        if grep -nE '\bNAME\b|TODO|XXX|\?\?\?' "$txt"; then echo "$n $f: placeholder"; exit 1; fi
        # a diameter, clearance or gap in metres (lengths under a metre a machinist reads)
        if grep -nE '\b(OD|ID|drift|clearance|gap|wire|coil OD|bore)( \(casing drift\))? [0-9]+\.[0-9]+ m\b' "$txt" |
            grep -vE ' m/'; then
            echo "$n $f: a diameter or gap in m"; exit 1
        fi
        if grep -nE '[0-9]\.[0-9]+ m rope' "$txt"; then echo "$n $f: rope in m"; exit 1; fi
        # a named quantity without its unit: "drift 118.2" at the end of a word run
        if grep -nE '\b(drift|clearance|gap|OD|ID|load|pull|limit|length) -?[0-9]+(\.[0-9]+)?([[:space:]]*$|[[:space:]]{2,}|[,;)])' "$txt"; then
            echo "$n $f: a number without its unit"; exit 1
        fi
    done
    # the appendix names the CSV beside the report
    tr '\n' ' ' <"$TMP/$n/report.txt" | grep -qF "are in report-survey.csv, the CSV file beside this report"
    test -s "$TMP/$n/report-survey.csv"
done

# C-47's checks table (p6): every value and limit with a unit, fit in mm
chk=$(sed -n '/^Checks of the recommended pair/,/^Similarity of the/p' "$TMP/c47/report.txt")
echo "$chk" | grep -qE '^fit +PASS +45\.21 mm +3\.000 mm clearance 45\.2 mm >= 3\.0 mm \(drift 118\.2 mm, block OD 73\.0 mm\)'
# rating: 604522 N (the 2-7/8 DP 6.85 body) / 1.5 = 403015 N is the limit column
echo "$chk" | grep -qE '^rating +PASS +2270 N +403015 N largest lab force 2270 N <= 403015 N \(pipe 604522 N / 1\.5\)'
# page 1: "PASS with N warnings (...)", N = the WARN rows of the checks table
warns=$(echo "$chk" | grep -cE '^[a-z-]+ +WARN ')
test "$warns" -eq 2
p1=$(pdftotext -f 1 -l 1 "$TMP/c47/report.pdf" - | tr '\n' ' ')
echo "$p1" | grep -qF "PASS with $warns warnings (high-side: 12.4 % of the section on the low side; dynamic: statically similar only)"
# the high-side detail says the same 12.4 %
echo "$chk" | grep -qF '12.4 % of the section'

# p4's fit/bend/inside is the checks' verdicts: Volve's 4 HWDP 29.70 fails fit (clearance -9.2 mm)
grep -qE '^5 DP 19\.50 +4 HWDP 29\.70 .* -9\.2 .* FAIL/FAIL/PASS$' "$TMP/volve/report.txt"
if grep -qE '(yes|no)/(yes|no)/(yes|no)' "$TMP/c47/report.txt" "$TMP/volve/report.txt"; then
    echo "p4 still shows yes/no rules"; exit 1
fi
# check.txt's bill: the chain pipe's OD in mm, the springs' wire and coil in mm
grep -qE "chain pipe +7\.105 +m +2-7/8 DP 6\.85 \(OD 73\.0 mm\)" "$TMP/c47/check.txt"
grep -qE 'wire [0-9]+\.[0-9] mm, coil OD [0-9]+\.[0-9] mm' "$TMP/c47/check.txt"
if grep -nE '\b(OD|ID|drift|wire|coil OD) 0\.[0-9]+ m\b' "$TMP/c47/check.txt"; then
    echo "check.txt: a diameter in m"; exit 1
fi
# C-47's 25-row verdict table stays on page 1 (it ran 3 rows onto page 2)
test "$(pdftotext -f 1 -l 1 -layout "$TMP/c47/report.pdf" - | grep -cE '(PASS|WARN|FAIL)( \(best\))? *$')" -eq 25
# C-47's broomstick chart: the buckling note sits inside the frame, right of
# the y axis's tick labels (it ran over them): its first word starts right of
# where the widest tick label "4500" ends
pages=$(pdfinfo "$TMP/c47/report.pdf" | sed -n 's/^Pages: *//p')
for p in $(seq 1 "$pages"); do
    pdftotext -f "$p" -l "$p" "$TMP/c47/report.pdf" - | grep -q 'Hookload while tripping' && break
done
pdftotext -f "$p" -l "$p" -bbox "$TMP/c47/report.pdf" "$TMP/broom.html"
note=$(sed -n 's/.*xMin="\([0-9.]*\)".*>sinusoidal<.*/\1/p' "$TMP/broom.html" | tail -n 1) # the chart is below the text
tick=$(sed -n 's/.*xMax="\([0-9.]*\)".*>4500<.*/\1/p' "$TMP/broom.html" | head -n 1)
test -n "$note" && test -n "$tick"
awk -v n="$note" -v t="$tick" 'BEGIN { exit !(n > t) }'
