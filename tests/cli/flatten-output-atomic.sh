# -o FILE writes atomically: a good run replaces the file, a failing run
# leaves the old file untouched and no temporary file behind.
out="$TMP/profile.json"
"$BENDRIG" flatten ../../designs/c47-buildup-survey.csv --method chord --lab-length 10 --format json -o "$out" || exit 1
grep -q '"factor":66.8,"stations":\[{"md":740.5,' "$out" || { cat "$out"; exit 1; }
cp "$out" "$TMP/before"
"$BENDRIG" flatten survey/bad-number.csv --format json -o "$out" 2>/dev/null
[ $? = 3 ] || exit 1
cmp -s "$out" "$TMP/before" || { echo "file changed by a failing run"; exit 1; }
[ "$(ls "$TMP" | grep -c tmp)" = 0 ] || { ls "$TMP"; exit 1; }
