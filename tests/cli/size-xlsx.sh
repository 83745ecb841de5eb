# bendrig size --format xlsx (issue 15): the live spreadsheet.  tests/unit/
# xlsx-check.py reads the workbook's sheet XML on its own (zipfile): the
# factor, each counterweight and each lab stiffness are formula cells whose
# cached value is size.csv's (size --format json for the factor), to the 16
# significant digits libxlsxwriter 1.1.4 writes.  The main job writes the
# same workbook as size.xlsx beside size.csv.  No file is left on failure.
set -e
py="$srcdir/tests/unit/xlsx-check.py"
d=../../designs/c47-buildup.yaml
"$BENDRIG" size "$d" --format csv >"$TMP/size.csv"
"$BENDRIG" size "$d" --format json >"$TMP/size.json"
"$BENDRIG" size "$d" --format xlsx -o "$TMP/a.xlsx"
python3 "$py" cached "$TMP/a.xlsx" "$TMP/size.csv" "$TMP/size.json"
# chosen by the name without --format; the chord model (the thesis's sheet)
"$BENDRIG" size "$d" --model chord --format csv >"$TMP/chord.csv"
"$BENDRIG" size "$d" --model chord -o "$TMP/chord.xlsx"
python3 "$py" cached "$TMP/chord.xlsx" "$TMP/chord.csv" "$TMP/size.json"
# Froude scaling (the stiffness divisor is 1) and the Volve-like design
"$BENDRIG" size "$d" --set lab.scaling=froude --format csv >"$TMP/fr.csv"
"$BENDRIG" size "$d" --set lab.scaling=froude -o "$TMP/fr.xlsx"
python3 "$py" cached "$TMP/fr.xlsx" "$TMP/fr.csv" "$TMP/size.json"
"$BENDRIG" size render/volve-f12.yaml --format csv >"$TMP/v.csv"
"$BENDRIG" size render/volve-f12.yaml --format json >"$TMP/v.json"
"$BENDRIG" size render/volve-f12.yaml -o "$TMP/v.xlsx"
python3 "$py" cached "$TMP/v.xlsx" "$TMP/v.csv" "$TMP/v.json"
# the main job: size.xlsx beside size.csv, the same numbers
"$BENDRIG" design "$d" -o "$TMP/out" >/dev/null
test -s "$TMP/out/size.xlsx"
python3 "$py" cached "$TMP/out/size.xlsx" "$TMP/out/size.csv" "$TMP/size.json"
# a bad design, an unwritable directory: no file, no temporary one
rc=0
"$BENDRIG" size bad/no-such-file.yaml -o "$TMP/bad.xlsx" 2>"$TMP/err" || rc=$?
test "$rc" = 3
test -z "$(ls "$TMP" | grep 'bad.xlsx')"
rc=0
"$BENDRIG" size "$d" -o "$TMP/no/such/dir.xlsx" 2>"$TMP/err" || rc=$?
test "$rc" = 4
grep -q 'no/such/dir.xlsx: error: cannot write' "$TMP/err"
# an existing file is replaced whole
echo old >"$TMP/a.xlsx"
"$BENDRIG" size "$d" -o "$TMP/a.xlsx"
python3 "$py" cached "$TMP/a.xlsx" "$TMP/size.csv" "$TMP/size.json"
test -z "$(ls "$TMP" | grep 'tmp')"
