# bendrig init -o refuses, leaving no file behind: an existing DESIGN (exit 2,
# kept as it was) unless --force, a DESIGN whose directory cannot be written
# to (exit 4), a --section outside the survey and a --string not in the
# catalog (exit 2), a survey without a bend (exit 3).
set -u
fail() { echo "FAIL: $*"; exit 1; }
survey="$srcdir/designs/volve-f11a-survey.csv"

mkdir -p "$TMP/old"
echo "my own design" >"$TMP/old/d.yaml"
"$BENDRIG" init "$survey" -o "$TMP/old/d.yaml" 2>"$TMP/err"
rc=$?
[ "$rc" = 2 ] || fail "existing file: exit $rc, want 2"
grep -q "d.yaml: error: the file exists; \`--force\` replaces it" "$TMP/err" || fail "existing file: $(cat "$TMP/err")"
[ "$(cat "$TMP/old/d.yaml")" = "my own design" ] || fail "existing file replaced"
[ "$(ls -A "$TMP/old")" = "d.yaml" ] || fail "left $(ls -A "$TMP/old")"
"$BENDRIG" init "$survey" -o "$TMP/old/d.yaml" --force || fail "--force: exit $?"
grep -q "^section: { from: 2140.00 m, to: 3030.00 m }" "$TMP/old/d.yaml" || fail "--force did not write the design"
[ "$(ls -A "$TMP/old")" = "d.yaml" ] || fail "--force left $(ls -A "$TMP/old")"

: >"$TMP/plain"
"$BENDRIG" init "$survey" -o "$TMP/plain/d.yaml" 2>"$TMP/err"
rc=$?
[ "$rc" = 4 ] || fail "unwritable directory: exit $rc, want 4"
grep -q "error: cannot write: Not a directory" "$TMP/err" || fail "unwritable: $(cat "$TMP/err")"
"$BENDRIG" init "$survey" -o "$TMP/none/d.yaml" 2>/dev/null
rc=$?
[ "$rc" = 4 ] || fail "missing directory: exit $rc, want 4"
[ ! -e "$TMP/none" ] || fail "missing directory created"

mkdir -p "$TMP/new"
"$BENDRIG" init "$survey" -o "$TMP/new/d.yaml" --section 100:3030 2>"$TMP/err"
rc=$?
[ "$rc" = 2 ] || fail "--section outside: exit $rc, want 2"
grep -q "is not inside the survey (MD 145.90 to 3762.00 m)" "$TMP/err" || fail "--section: $(cat "$TMP/err")"
"$BENDRIG" init "$survey" -o "$TMP/new/d.yaml" --string "5 DP 19.5" 2>"$TMP/err"
rc=$?
[ "$rc" = 2 ] || fail "--string unknown: exit $rc, want 2"
grep -q "did you mean '5 DP 19.50'" "$TMP/err" || fail "--string: $(cat "$TMP/err")"
"$BENDRIG" init "$survey" -o "$TMP/new/d.yaml" --section 2140:2145 2>"$TMP/err"
rc=$?
[ "$rc" = 2 ] || fail "factor below 1: exit $rc, want 2"
"$BENDRIG" init "$srcdir/tests/data/init/vertical.csv" -o "$TMP/new/d.yaml" 2>"$TMP/err"
rc=$?
[ "$rc" = 3 ] || fail "vertical well: exit $rc, want 3"
grep -q "error: no bend" "$TMP/err" || fail "vertical: $(cat "$TMP/err")"
[ -z "$(ls -A "$TMP/new")" ] || fail "refused runs left $(ls -A "$TMP/new")"

"$BENDRIG" init "$survey" -o "$TMP/new/d.yaml" --format json 2>"$TMP/err"
rc=$?
[ "$rc" = 2 ] || fail "-o with --format: exit $rc, want 2"
"$BENDRIG" init "$survey" --section 680:1560 >/dev/null 2>"$TMP/err"
rc=$?
[ "$rc" = 2 ] || fail "--section without -o: exit $rc, want 2"
grep -q "go with -o DESIGN" "$TMP/err" || fail "--section without -o: $(cat "$TMP/err")"
[ -z "$(ls -A "$TMP/new")" ] || fail "usage errors left $(ls -A "$TMP/new")"

# --section, --string and --lab-length go into the design, which runs.
"$BENDRIG" init "$survey" -o "$TMP/new/d.yaml" --section 680:1560 --string "3-1/2 DP 9.50" \
    --lab-length 8 || fail "options: exit $?"
grep -q "^section: { from: 680.00 m, to: 1560.00 m }" "$TMP/new/d.yaml" || fail "no --section"
grep -q "^  string: 3-1/2 DP 9.50" "$TMP/new/d.yaml" || fail "no --string"
grep -q "^  bent_pipe_length: 8 m" "$TMP/new/d.yaml" || fail "no --lab-length"
"$BENDRIG" check "$TMP/new/d.yaml" >/dev/null 2>&1
rc=$?
[ "$rc" = 0 ] || [ "$rc" = 1 ] || fail "check of the --section design: exit $rc"
exit 0
