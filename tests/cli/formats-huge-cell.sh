# Issue 17 item 8: a cell is never cut at a fixed width.  A catalog mass of
# 1.3e304 kg/m printed as a 63-digit integer cut at the cell's buffer; tables
# now print from 1e15 on in exponent form and CSV every digit (1.3e+304).
# Once the catalog bounds the mass (issue 17 item 8, at the key) the file is
# refused instead; either way no cell is cut (tests/unit/test-out pins the
# formatting itself).
set -e
rc=0
"$BENDRIG" catalog formats/huge-mass.yaml >"$TMP/table" 2>"$TMP/err" || rc=$?
if [ "$rc" = 0 ]; then
    grep -q '^HUGE  drillpipe .* 1\.300e+304 ' "$TMP/table"
    "$BENDRIG" catalog formats/huge-mass.yaml --format csv | grep -q '^HUGE,drillpipe,60.3,50.7,,1.3e+304,'
    ! grep -q '[0-9]\{20\}' "$TMP/table"
else
    test "$rc" = 3
    grep -q 'mass must be between 0 and [0-9]* kg/m' "$TMP/err"
fi
