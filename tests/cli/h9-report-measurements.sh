# The report of a design with rig logs (issue 8): the section "Measured
# against simulated loads" with the calibration the design asks for, an
# overlay plot per load cell and the error table, whose numbers are those of
# `bendrig simulate --compare` and `bendrig fit`; reproducible with
# SOURCE_DATE_EPOCH.
set -e
D=../../designs/fit-example.yaml
SOURCE_DATE_EPOCH=1781308800 "$BENDRIG" report $D -o "$TMP/a.pdf"
SOURCE_DATE_EPOCH=1781308800 "$BENDRIG" report $D -o "$TMP/b.pdf"
cmp "$TMP/a.pdf" "$TMP/b.pdf"
pdftotext -layout "$TMP/a.pdf" "$TMP/a.txt"
for s in '1. Summary' '2. Dynamic simulation' '3. Measured against simulated loads' \
    'Calibration (bendrig fit)' 'Log fit-example-log.csv: 1601 samples' 'Top load (hookload)' \
    'Bottom load' 'simulated (design)' 'simulated (fitted)'; do
    grep -qF "$s" "$TMP/a.txt" || { echo "missing: $s"; exit 1; }
done
# RMS, bias and max error of the design parameters as `simulate --compare` prints them.
"$BENDRIG" simulate $D --compare ../../designs/fit-example-log.csv --format csv >"$TMP/cmp.csv"
for load in top bottom; do
    line=$(grep "^$load," "$TMP/cmp.csv")
    rms=$(echo "$line" | cut -d, -f3)
    bias=$(echo "$line" | cut -d, -f4)
    max=$(echo "$line" | cut -d, -f5)
    printf '%s design parameters 1601 %.2f %.2f %.2f\n' $load $rms $bias $max >"$TMP/want"
    grep -Eq "^ *$load +design parameters +1601 +$(printf '%.2f' $rms) +$(printf '%.2f' $bias) +$(printf '%.2f' $max) " "$TMP/a.txt" ||
        { echo "row differs from:"; cat "$TMP/want"; grep "$load" "$TMP/a.txt"; exit 1; }
done
# The fitted friction factor and damping as `bendrig fit` prints them.
"$BENDRIG" fit $D --format csv >"$TMP/fit.csv"
# (the CSV has every digit; the report 6 significant ones)
mu=$(printf '%.6g' "$(grep '^friction,' "$TMP/fit.csv" | cut -d, -f3)")
dmp=$(printf '%.6g' "$(grep '^damping,' "$TMP/fit.csv" | cut -d, -f3)")
grep -Eq "^ *friction +$mu " "$TMP/a.txt"
grep -Eq "^ *damping \[N\*s/m\] +$dmp " "$TMP/a.txt"
# A full design with a simulation and a log: the section follows the simulation.
sed 's#\.\./\.\./\.\./designs/#'"$PWD"'/../../designs/#' render/c47-sim.yaml >"$TMP/full.yaml"
"$BENDRIG" fit "$TMP/full.yaml" --synthesize "$TMP/log.csv" --noise 0.01 --seed 4
printf 'measurements:\n  logs: [log.csv]\n' >>"$TMP/full.yaml"
"$BENDRIG" report "$TMP/full.yaml" -o "$TMP/f.pdf"
pdftotext -layout "$TMP/f.pdf" "$TMP/f.txt"
grep -qF '7. Dynamic simulation' "$TMP/f.txt"
grep -qF '8. Measured against simulated loads' "$TMP/f.txt"
grep -qF 'Appendix: section stations' "$TMP/f.txt"
# no fit asked for: no calibration, no fitted rows
if grep -qF 'Calibration' "$TMP/f.txt"; then exit 1; fi
if grep -qF 'fitted parameters' "$TMP/f.txt"; then exit 1; fi
# A log that is not there: located at the design's entry, nothing written.
printf 'measurements:\n  logs: [missing.csv]\n' >"$TMP/tail"
sed '/^measurements:/,$d' "$TMP/full.yaml" >"$TMP/m.yaml"
cat "$TMP/tail" >>"$TMP/m.yaml"
rc=0
"$BENDRIG" report "$TMP/m.yaml" -o "$TMP/m.pdf" 2>"$TMP/err" || rc=$?
test $rc -eq 3
grep -q "m.yaml:[0-9]*:[0-9]*: error: cannot read log" "$TMP/err"
test ! -e "$TMP/m.pdf"
