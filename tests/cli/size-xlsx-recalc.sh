# size.xlsx recalculated by another program (issue 15): LibreOffice headless
# (soffice; not a build dependency: exit 77, a skip, when it is absent)
# recalculates the workbook with every cached value stripped, and each of
# its 115 formulas agrees with bendrig's value to 1e-13 relative (measured
# 4.3e-15: LibreOffice saves 15 significant digits).  Then the inputs are
# edited in the sheet: friction 0.25 -> 0.3 moves the counterweights (145.96
# -> 161.03 kg for 2-3/8 DP 4.85) to what `size --set field.friction=0.3`
# says, and a 12 m bent pipe moves counterweights and lab stiffnesses to
# `--set lab.bent_pipe_length=12`'s, both to 1e-13 relative.
set -e
command -v soffice >/dev/null 2>&1 || { echo "soffice (LibreOffice) not installed"; exit 77; }
py="$srcdir/tests/unit/xlsx-check.py"
d=../../designs/c47-buildup.yaml
"$BENDRIG" size "$d" --format csv >"$TMP/size.csv"
"$BENDRIG" size "$d" -o "$TMP/a.xlsx"
python3 "$py" recalc "$TMP/a.xlsx" >"$TMP/r.csv"
python3 "$py" compare "$TMP/r.csv" "$TMP/size.csv" 1e-13
"$BENDRIG" size "$d" --set field.friction=0.3 --format csv >"$TMP/f.csv"
python3 "$py" recalc "$TMP/a.xlsx" friction=0.3 >"$TMP/rf.csv"
python3 "$py" compare "$TMP/rf.csv" "$TMP/f.csv" 1e-13
! python3 "$py" compare "$TMP/rf.csv" "$TMP/size.csv" 1e-3 2>/dev/null
"$BENDRIG" size "$d" --set 'lab.bent_pipe_length=12 m' --format csv >"$TMP/l.csv"
python3 "$py" recalc "$TMP/a.xlsx" lab_len=12 >"$TMP/rl.csv"
python3 "$py" compare "$TMP/rl.csv" "$TMP/l.csv" 1e-13
# the chord model: the section's upper force is a formula too
"$BENDRIG" size "$d" --model chord --format csv >"$TMP/c.csv"
"$BENDRIG" size "$d" --model chord -o "$TMP/c.xlsx"
python3 "$py" recalc "$TMP/c.xlsx" >"$TMP/rc.csv"
python3 "$py" compare "$TMP/rc.csv" "$TMP/c.csv" 1e-13
# two friction factors (cased above a shoe in the slant below, open hole
# below it): the open-hole input moves the counterweight as --set does
s=xlsx/c47-shoe.yaml
"$BENDRIG" size "$s" --format csv >"$TMP/s.csv"
"$BENDRIG" size "$s" -o "$TMP/s.xlsx"
python3 "$py" recalc "$TMP/s.xlsx" >"$TMP/rs.csv"
python3 "$py" compare "$TMP/rs.csv" "$TMP/s.csv" 1e-13
"$BENDRIG" size "$s" --set field.friction.open=0.4 --format csv >"$TMP/s4.csv"
python3 "$py" recalc "$TMP/s.xlsx" friction_open=0.4 >"$TMP/rs4.csv"
python3 "$py" compare "$TMP/rs4.csv" "$TMP/s4.csv" 1e-13
