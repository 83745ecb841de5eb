# A failing run leaves no new file at -o and does not replace an existing one
# (issue 7); a succeeding run does write it, so this test can fail.
set -u
fail() { echo "FAIL: $*"; exit 1; }

# Each failing command, with -o: exit 3, nothing written, no temp file left.
for args in "survey bad/survey-nan.csv" "survey bad/survey-empty.csv" \
    "flatten bad/survey-decreasing-md.csv" "drag bad/design-friction-1.4.yaml" \
    "drag bad/design-alias-bomb.yaml" "catalog bad/catalog-id-above-od.yaml" \
    "size bad/design-missing-survey.yaml"; do
    d="$TMP/new"; rm -rf "$d"; mkdir -p "$d"
    # shellcheck disable=SC2086
    "$BENDRIG" $args -o "$d/result.txt" >/dev/null 2>&1
    rc=$?
    [ "$rc" = 3 ] || fail "$args: exit $rc, want 3"
    [ -z "$(ls -A "$d")" ] || fail "$args: left $(ls -A "$d")"

    d="$TMP/old"; rm -rf "$d"; mkdir -p "$d"
    echo "previous result" >"$d/result.txt"
    "$BENDRIG" $args -o "$d/result.txt" >/dev/null 2>&1
    rc=$?
    [ "$rc" = 3 ] || fail "$args: exit $rc, want 3 (existing -o)"
    [ "$(cat "$d/result.txt")" = "previous result" ] || fail "$args: replaced the existing file"
    [ "$(ls -A "$d")" = "result.txt" ] || fail "$args: left $(ls -A "$d")"
done

# The control: a good input does replace the file.
echo "previous result" >"$TMP/good.txt"
"$BENDRIG" survey robust/survey.csv -o "$TMP/good.txt" >/dev/null || fail "good survey failed"
grep -q "previous result" "$TMP/good.txt" && fail "good survey did not replace the file"
grep -q "^# robust/survey.csv" "$TMP/good.txt" || fail "good survey wrote no table"
exit 0
