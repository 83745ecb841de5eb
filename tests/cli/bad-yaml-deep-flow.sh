# Flow nesting one million levels deep ("[[[[..."), generated here: rejected
# at the 65th bracket in well under a second.  libyaml's scanner alone is
# quadratic in the flow depth (100000 levels took minutes before yamldoc
# checked the depth ahead of it) (issue 7).
set -u
fail() { echo "FAIL: $*"; exit 1; }
awk 'BEGIN { printf "pipes: "; for (i = 0; i < 1000000; i++) printf "["; for (i = 0; i < 1000000; i++) printf "]"; print "" }' \
    >"$TMP/deep.yaml"
t0=$(date +%s)
"$BENDRIG" catalog "$TMP/deep.yaml" >/dev/null 2>"$TMP/err"
rc=$?
t1=$(date +%s)
[ "$rc" = 3 ] || fail "exit $rc, want 3"
grep -q "deep.yaml:1:72: error: nesting deeper than 64 levels" "$TMP/err" || fail "message: $(head -n 1 "$TMP/err")"
[ $((t1 - t0)) -le 5 ] || fail "took $((t1 - t0)) s"
# The same for flow mappings (500000 levels, under the 4 MiB limit), in a design.
awk 'BEGIN { printf "name: "; for (i = 0; i < 500000; i++) printf "{a: "; for (i = 0; i < 500000; i++) printf "}"; print "" }' \
    >"$TMP/deep2.yaml"
t0=$(date +%s)
"$BENDRIG" drag "$TMP/deep2.yaml" >/dev/null 2>"$TMP/err"
rc=$?
t1=$(date +%s)
[ "$rc" = 3 ] || fail "mapping: exit $rc, want 3"
grep -q "nesting deeper than 64 levels" "$TMP/err" || fail "mapping: $(head -n 1 "$TMP/err")"
[ $((t1 - t0)) -le 5 ] || fail "mapping: took $((t1 - t0)) s"
exit 0
