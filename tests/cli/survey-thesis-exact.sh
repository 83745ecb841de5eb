# issue 2: the thesis table as printed gives, run beside it, exactly
# "c47-buildup-survey-thesis.tsv:23:3: error: inclination is missing at MD 1326.1 m"
# (one error per blank required cell, exit status 3, nothing on stdout).
cd ../../designs || exit 1
"$BENDRIG" survey c47-buildup-survey-thesis.tsv >"$TMP/out" 2>"$TMP/err"
rc=$?
[ "$rc" = 3 ] || { echo "status $rc, want 3"; exit 1; }
[ ! -s "$TMP/out" ] || { echo "partial output on stdout"; exit 1; }
grep -qx 'bendrig: c47-buildup-survey-thesis.tsv:23:3: error: inclination is missing at MD 1326.1 m' "$TMP/err" || { cat "$TMP/err"; exit 1; }
n=$(grep -c ': error: ' "$TMP/err")
[ "$n" = 4 ] || { echo "$n errors, want 4"; exit 1; }
