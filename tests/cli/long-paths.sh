# Long paths are used whole or refused, never cut (issue 17 item 2).  A design
# whose path is over 511 bytes fits the rig log beside it (the old 512-byte
# copy of the path resolved the log in a parent folder); a catalog whose
# resolved path would pass 4095 bytes is refused by name (the old code cut
# "cat-copy.yaml.missing.yaml" to "cat-copy.yaml" and loaded that).
set -u
fail() { echo "FAIL: $*"; exit 1; }
d200=$(printf 'd%.0s' $(seq 200))

# 1. Design path of ~630 bytes: same fit as the short path.
long="$TMP/$d200/$d200/$d200"
mkdir -p "$long" || fail "mkdir"
cp fit/small.yaml fit/small-log.csv "$long/"
[ ${#long} -gt 600 ] || fail "path not long enough"
"$BENDRIG" fit fit/small.yaml --format json >"$TMP/short.json" 2>&1 || fail "short fit: $(cat "$TMP/short.json")"
"$BENDRIG" fit "$long/small.yaml" --format json >"$TMP/long.json" 2>"$TMP/err" || fail "long fit: $(cat "$TMP/err")"
# Same parameters; only the file names differ.
sed 's#"\(file\|design\|path\)":"[^"]*"##g' "$TMP/short.json" >"$TMP/a"
sed 's#"\(file\|design\|path\)":"[^"]*"##g' "$TMP/long.json" >"$TMP/b"
cmp -s "$TMP/a" "$TMP/b" || fail "the long path fitted something else"
grep -q "$long/small-log.csv" "$TMP/long.json" || fail "log file name cut: $(cat "$TMP/long.json")"

# 2. Catalog named relative to a design ~4070 bytes deep (relative path, so
#    the system calls still take it): refused, naming the catalog.
#    (the design's own path stays under 4096 bytes, so it can be opened).
cd "$TMP" || fail "cd"
d250=$(printf 'c%.0s' $(seq 250))
deep=.
for i in $(seq 16); do deep="$deep/$d250"; done
deep="$deep/$(printf 'e%.0s' $(seq 55))" # 4074 bytes: the design opens, the catalog would not fit
mkdir -p "$deep" || fail "mkdir deep"
sed 's|^survey: .*|survey: s.csv|' "$OLDPWD/robust/design.yaml" >"$deep/x.yaml"
echo "catalog: cat-copy.yaml.missing.yaml" >>"$deep/x.yaml"
cp "$OLDPWD/robust/survey.csv" "$deep/s.csv"
cp "$OLDPWD/robust/catalog.yaml" "$deep/cat-copy.yaml"
"$BENDRIG" size "$deep/x.yaml" >"$TMP/out" 2>"$TMP/err"
rc=$?
[ "$rc" = 3 ] || fail "deep catalog: exit $rc, want 3; $(cut -c1-300 "$TMP/err")"
grep -q "catalog path 'cat-copy.yaml.missing.yaml' is longer than 4095 bytes" "$TMP/err" ||
    fail "deep catalog said $(cut -c1-300 "$TMP/err")"
[ -s "$TMP/out" ] && fail "deep catalog printed a result"
exit 0
