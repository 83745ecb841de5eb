# bendrig check --units field: the tables are in field units (lengths ft,
# diameters and gaps in, masses lbm, forces lbf, stiffness lbf/in) while the
# JSON stays SI, byte for byte the same as without --units.
set -e
"$BENDRIG" check ../../designs/c47-buildup.yaml --format json >"$TMP/si.json"
"$BENDRIG" check ../../designs/c47-buildup.yaml --format json --units field >"$TMP/field.json"
cmp "$TMP/si.json" "$TMP/field.json"
grep -q '"detail":"clearance 57.9 mm >= 3.0 mm' "$TMP/si.json"
"$BENDRIG" check ../../designs/c47-buildup.yaml --units field --format csv >"$TMP/field.csv"
# API drift 4.78 - 1/8 = 4.655 in; 4.655 in - 2.375 in = 2.280 in; 3 mm = 0.118 in;
# 10 m = 32.808 ft
grep -q 'clearance 2.280 in >= 0.118 in (drift 4.655 in, block OD 2.375 in)' "$TMP/field.csv"
"$BENDRIG" check ../../designs/c47-buildup.yaml --units field --format csv --table bill >"$TMP/bill.csv"
grep -q '^bent pipe (casing),32.808[0-9]*,ft,' "$TMP/bill.csv"
! grep -q '[0-9] m[ ,)]\|[0-9] kg\|[0-9] N[ ,/)]' "$TMP/field.csv" "$TMP/bill.csv"
