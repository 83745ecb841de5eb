# Issue 11: `bendrig design --units field` writes its tables in field units,
# the same tables `size`, `drag` and `check` print with --units field, all
# from the one sizing; the summary follows (ft, lbm, lbf).  --format is
# refused (the files have fixed formats; see bendrig(1)).
set -e
d=../../designs/c47-buildup.yaml
"$BENDRIG" design "$d" --units field -o "$TMP/D" >"$TMP/summary"
head -1 "$TMP/D/size.csv" | grep -q 'field lower \[lbf\]'
head -1 "$TMP/D/drag.csv" | grep -q 'Lower \[lbf\]'
"$BENDRIG" size "$d" --units field --format csv | cmp - "$TMP/D/size.csv"
"$BENDRIG" drag "$d" --units field --format csv | cmp - "$TMP/D/drag.csv"
"$BENDRIG" check "$d" --units field | cmp - "$TMP/D/check.txt"
# 10 m / 0.3048 = 32.81 ft; the counterweight to order 128.397 kg x 2.20462 = 283.1 lbm
grep -q 'factor 66.8 to a 32.81 ft bent pipe' "$TMP/summary"
grep -q 'counterweight to order 283.1 lbm' "$TMP/summary"
# SI stays the default
"$BENDRIG" design "$d" -o "$TMP/S" >/dev/null
head -1 "$TMP/S/size.csv" | grep -q 'field lower \[N\]'
