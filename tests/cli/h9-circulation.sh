# lab.circulation: true draws the circulation parts (thesis ch. 3.3 parts
# 10, 12-16 and 20) in the layout and lists them in the report, without a
# command-line flag; --no-circulation overrides the key, and --circulation
# still turns them on for a design without it.  Parts not fitted are listed
# as such (the numbers run 1-20), so "absent" means every one of the seven
# says "not fitted".
set -e
parts='Fluid piping|Flowmeter|Two-phase separator|Mud tank|Cuttings tank|Mud pump|Pipe T & seal'
"$BENDRIG" layout h9/circulation.yaml -o "$TMP/l.pdf"
pdftotext -layout "$TMP/l.pdf" "$TMP/l.txt"
test "$(grep -Ec "$parts" "$TMP/l.txt")" -eq 7
if grep -qF 'not fitted' "$TMP/l.txt"; then exit 1; fi
"$BENDRIG" layout h9/circulation.yaml --no-circulation -o "$TMP/n.pdf"
pdftotext -layout "$TMP/n.pdf" "$TMP/n.txt"
test "$(grep -E "$parts" "$TMP/n.txt" | grep -c 'not fitted')" -eq 7
grep -qF 'Mass-spring chain' "$TMP/n.txt"
# The design without the key: none, unless asked for on the command line.
"$BENDRIG" layout ../../designs/c47-buildup.yaml -o "$TMP/c.pdf"
test "$(pdftotext -layout "$TMP/c.pdf" - | grep -E "$parts" | grep -c 'not fitted')" -eq 7
"$BENDRIG" layout ../../designs/c47-buildup.yaml --circulation -o "$TMP/c.pdf"
test "$(pdftotext -layout "$TMP/c.pdf" - | grep -E "$parts" | grep -vc 'not fitted')" -eq 7
# The report lists them in section 6 (and not without the key).
"$BENDRIG" report h9/circulation.yaml -o "$TMP/r.pdf"
pdftotext -layout "$TMP/r.pdf" "$TMP/r.txt"
grep -qF 'Parts for circulation tests' "$TMP/r.txt"
grep -Eq '^ *16 +Mud pump +liquid flow' "$TMP/r.txt"
"$BENDRIG" report h9/circulation.yaml --no-circulation -o "$TMP/r.pdf"
if pdftotext "$TMP/r.pdf" - | grep -qF 'Parts for circulation tests'; then exit 1; fi
# bendrig design: the same key reaches both documents.
"$BENDRIG" design h9/circulation.yaml -o "$TMP/out" >/dev/null
pdftotext "$TMP/out/layout.pdf" - | grep -qF 'Mud pump'
pdftotext "$TMP/out/report.pdf" - | grep -qF 'Parts for circulation tests'
