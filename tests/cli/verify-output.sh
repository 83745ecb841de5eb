# bendrig verify -o FILE writes what stdout gets, atomically; a design that
# cannot be verified leaves FILE as it was and prints nothing (issue 12).
set -u
fail() { echo "FAIL: $*"; exit 1; }
d=../../designs/c47-buildup.yaml
"$BENDRIG" verify "$d" --scaling froude --format json >"$TMP/stdout" || fail "stdout run"
"$BENDRIG" verify "$d" --scaling froude --format json -o "$TMP/v.json" || fail "-o run"
cmp -s "$TMP/stdout" "$TMP/v.json" || fail "-o differs from stdout"
[ "$(wc -l <"$TMP/v.json")" = 1 ] || fail "one law, one line"
"$BENDRIG" verify "$d" --format json >"$TMP/both" || fail "both laws"
[ "$(wc -l <"$TMP/both")" = 2 ] || fail "both laws, two lines"
grep -q '^{"scaling":"thesis","factor":66.8,"time_factor":1,"field":{"hkl_static":' "$TMP/both" ||
    fail "thesis line: $(head -1 "$TMP/both")"
grep -q '"error":{"static":[^,]*,"peak":[^,]*,"end":[^,]*,"rms":[^}]*},"rise_ratio":' "$TMP/both" ||
    fail "error keys"
echo keep >"$TMP/keep"
"$BENDRIG" verify ../../designs/thesis-chain.yaml -o "$TMP/keep" >"$TMP/out" 2>"$TMP/err"
[ $? = 3 ] || fail "no survey: exit status"
[ "$(cat "$TMP/keep")" = keep ] || fail "-o file changed on failure"
[ -s "$TMP/out" ] && fail "printed on failure"
exit 0
