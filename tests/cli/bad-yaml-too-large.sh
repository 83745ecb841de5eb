# A YAML file over YAMLDOC_MAX_BYTES (4 MiB), generated here: rejected before
# libyaml builds its node tree (which needs ~80 bytes per input byte) (issue 7).
set -u
awk 'BEGIN { printf "pipes: ["; for (i = 0; i < 2100000; i++) printf "1,"; print "]" }' >"$TMP/big.yaml"
"$BENDRIG" catalog "$TMP/big.yaml" >/dev/null 2>"$TMP/err"
rc=$?
[ "$rc" = 3 ] || { echo "FAIL: exit $rc, want 3"; exit 1; }
grep -q "big.yaml: error: file larger than 4194304 bytes" "$TMP/err" || { echo "FAIL: $(cat "$TMP/err")"; exit 1; }
exit 0
