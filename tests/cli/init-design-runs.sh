# The design `bendrig init SURVEY -o DESIGN` writes runs through `bendrig
# design` as it stands (exit 0 or 1: checks pass or fail, never a design
# error) and gives a report, on every shipped survey (designs/*-survey.csv,
# the Volve 15/9-F-11 A survey among them), written in a directory other
# than the survey's so the relative survey path is exercised.
set -u
fail() { echo "FAIL: $*"; exit 1; }
n=0
for survey in "$srcdir"/designs/*-survey.csv; do
    name=$(basename "$survey" .csv)
    mkdir -p "$TMP/$name/sub"
    design="$TMP/$name/sub/design.yaml"
    "$BENDRIG" init "$survey" -o "$design" || fail "$name: init exited $?"
    grep -q "^survey: { file: \.\./" "$design" || fail "$name: survey not relative: $(grep '^survey' "$design")"
    "$BENDRIG" design "$design" -o "$TMP/$name/out" >"$TMP/$name/design.txt" 2>&1
    rc=$?
    [ "$rc" = 0 ] || [ "$rc" = 1 ] || { cat "$TMP/$name/design.txt"; fail "$name: design exited $rc"; }
    [ -s "$TMP/$name/out/report.pdf" ] || fail "$name: no report.pdf"
    echo "$name: design exit $rc, $(grep '^checks' "$TMP/$name/design.txt")"
    n=$((n + 1))
done
[ "$n" -ge 4 ] || fail "only $n shipped surveys found"
grep -q "volve-f11a" "$TMP"/volve-f11a-survey/sub/design.yaml || fail "no Volve F-11 A design"
exit 0
