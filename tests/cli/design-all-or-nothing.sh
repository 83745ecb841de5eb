# design -o DIR is all or nothing (issue 17 item 4): with DIR/report.pdf a
# directory, or DIR/check.txt read-only, the run fails with exit 4 and DIR
# is left exactly as it was (no file moved in, none replaced, no staging
# directory left); a run with nothing in the way replaces every file.
set -u
fail() { echo "FAIL: $*"; exit 1; }
D=../../designs/c47-buildup.yaml
snap() { (cd "$1" && find . -printf '%p %y %m %s\n' | sort && cat size.csv 2>/dev/null) >"$2"; }

mkdir -p "$TMP/out/report.pdf"
echo "old size" >"$TMP/out/size.csv"
snap "$TMP/out" "$TMP/before"
"$BENDRIG" design "$D" -o "$TMP/out" >"$TMP/o" 2>"$TMP/e"
rc=$?
[ "$rc" = 4 ] || fail "report.pdf a directory: exit $rc, want 4"
grep -q "report.pdf: error: cannot write: Is a directory" "$TMP/e" || fail "said $(cat "$TMP/e")"
snap "$TMP/out" "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" || fail "DIR changed: $(diff "$TMP/before" "$TMP/after")"

# A read-only target (the last but one moved): the same.
rmdir "$TMP/out/report.pdf"
echo "old check" >"$TMP/out/check.txt"
chmod 444 "$TMP/out/check.txt"
snap "$TMP/out" "$TMP/before"
"$BENDRIG" design "$D" -o "$TMP/out" >"$TMP/o" 2>"$TMP/e"
rc=$?
[ "$rc" = 4 ] || fail "read-only check.txt: exit $rc, want 4"
snap "$TMP/out" "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" || fail "DIR changed: $(diff "$TMP/before" "$TMP/after")"

# Nothing in the way: every file replaced, the old mode kept.
chmod 640 "$TMP/out/check.txt"
"$BENDRIG" design "$D" -o "$TMP/out" >"$TMP/o" 2>"$TMP/e" || fail "clean run: $(cat "$TMP/e")"
grep -q "old" "$TMP/out/size.csv" && fail "size.csv not replaced"
[ "$(stat -c %a "$TMP/out/check.txt")" = 640 ] || fail "check.txt mode not kept"
[ "$(ls -A "$TMP/out" | wc -l)" = 10 ] || fail "files: $(ls -A "$TMP/out")" # with report-survey.csv, hkl.csv, size-equiv.csv, size-chains.csv, size.xlsx
exit 0
