# size -o FILE writes the file atomically (nothing on stdout); check -o FILE
# too, keeping its exit status; the JSON of check names the best pair.
set -e
"$BENDRIG" size ../../designs/c47-buildup.yaml --model chord --format json -o "$TMP/size.json" >"$TMP/stdout"
test ! -s "$TMP/stdout"
grep -q '^{"factor":66.8,' "$TMP/size.json"
test -z "$(ls "$TMP" | grep -v '^size.json$' | grep -v '^stdout$' | grep -v '^\.')"
# (soft-string: under the chord model the rig model reads ~10 % above the targets, so the
# reading check warns on every pair; check-iscwsa1-chord shows that)
"$BENDRIG" check ../../designs/c47-buildup.yaml --format json -o "$TMP/check.json"
awk -f size/json-flat.awk "$TMP/check.json" >"$TMP/flat"
grep -q '^best.pipe	"2-3/8 DP 4.85"$' "$TMP/flat"
grep -q '^best.chain	"2-7/8 DP 6.85"$' "$TMP/flat"
# pair 1 passes every check but may warn on the rig model's reading (issue 12)
grep -q '^pairs.1.status	"\(PASS\|WARN\)"$' "$TMP/flat"
grep -q '^pairs.0.checks.2.id	"inside"$' "$TMP/flat"
grep -q '^pairs.0.checks.2.status	"FAIL"$' "$TMP/flat"
