# The renderer split (issue 16): `bendrig --version` and `bendrig survey` on
# a 25-station file map no cairo or pango library (LD_DEBUG=files lists
# every object the dynamic loader opens); a drawing command does (it runs in
# bendrig-render, which bendrig execs with the same arguments, --set
# included); BENDRIG_RENDER names another helper, and one that cannot run
# is a system error (exit 4) that writes nothing.
set -eu
S=$srcdir/designs/c47-buildup-survey.csv
D=$srcdir/designs/c47-buildup.yaml
LD_DEBUG=files "$BENDRIG" --version >"$TMP/v.out" 2>"$TMP/v.ld"
grep -q "calling init" "$TMP/v.ld" # LD_DEBUG works here
if grep -E "lib(cairo|pango|pangocairo|glib|fontconfig|harfbuzz|freetype)" "$TMP/v.ld"; then exit 1; fi
LD_DEBUG=files "$BENDRIG" survey "$S" >"$TMP/s.out" 2>"$TMP/s.ld"
[ "$(grep -c '^ *[0-9]' "$TMP/s.out")" -ge 25 ]
if grep -E "lib(cairo|pango|pangocairo|glib|fontconfig|harfbuzz|freetype)" "$TMP/s.ld"; then exit 1; fi
LD_DEBUG=files "$BENDRIG" layout "$D" --set field.friction=0.3 -o "$TMP/l.pdf" 2>"$TMP/l.ld"
grep -q "libcairo" "$TMP/l.ld"
grep -q "libpango" "$TMP/l.ld"
head -c 5 "$TMP/l.pdf" | grep -q '%PDF-'
# the same drawing from the helper itself, --set and all
SOURCE_DATE_EPOCH=1 "$BENDRIG" layout "$D" --set field.friction=0.3 -o "$TMP/a.svg"
SOURCE_DATE_EPOCH=1 "$builddir/bendrig-render" layout "$D" --set field.friction=0.3 -o "$TMP/b.svg"
cmp "$TMP/a.svg" "$TMP/b.svg"
rc=0
BENDRIG_RENDER="$TMP/none" "$BENDRIG" report "$D" -o "$TMP/r.pdf" 2>"$TMP/r.err" || rc=$?
[ "$rc" -eq 4 ]
[ ! -e "$TMP/r.pdf" ]
grep -qx "bendrig: cannot run the renderer $TMP/none: No such file or directory" "$TMP/r.err"
