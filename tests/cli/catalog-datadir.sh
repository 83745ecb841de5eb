# A shipped name is found in $BENDRIG_DATADIR/catalogs first; a missing one
# says where it looked and exits 3.
set -e
mkdir -p "$TMP/catalogs"
cp design/bad-catalog.yaml "$TMP/catalogs/mine.yaml"
sed -i '/broken/d' "$TMP/catalogs/mine.yaml"
BENDRIG_DATADIR="$TMP" "$BENDRIG" catalog mine --format csv >"$TMP/out"
grep -q '^2-3/8 DP 4.85,drillpipe,' "$TMP/out"
[ "$(wc -l <"$TMP/out")" -eq 2 ]
set +e
BENDRIG_DATADIR="$TMP" "$BENDRIG" catalog nosuch 2>"$TMP/err"
rc=$?
set -e
[ "$rc" -eq 3 ]
grep -q "error: catalog 'nosuch' not found (looked for $TMP/catalogs/nosuch.yaml" "$TMP/err"
