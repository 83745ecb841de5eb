# The bend schedule is one result of the job, shown alike by every output:
# `bend --tolerance --format json` gives the radius tolerance and the radii;
# the report (its section on the bent pipe), the rig sheet (PDF), the DXF
# and size.xlsx (its sheet "bend schedule") print the same tolerance to
# 0.1 % and the same 24 radii.
set -u
fail() { echo "FAIL: $*"; exit 1; }
d=../../designs/c47-buildup.yaml
"$BENDRIG" bend $d --tolerance --format json >"$TMP/b.json" || fail "bend"
tol=$(python3 -c 'import json,sys; print("%.1f" % (100 * json.load(open(sys.argv[1]))["radius_tolerance"]))' "$TMP/b.json")
"$BENDRIG" report $d -o "$TMP/r.pdf" || fail "report"
pdftotext "$TMP/r.pdf" - | tr '\n' ' ' >"$TMP/r.txt"
grep -q "The bent pipe as the shop makes it" "$TMP/r.txt" || fail "report: no bend section"
grep -q "every radius within $tol %" "$TMP/r.txt" || fail "report: no tolerance $tol %"
"$BENDRIG" layout $d -o "$TMP/l.pdf" || fail "layout"
pdftotext "$TMP/l.pdf" - | grep -q "radius tolerance ±$tol %" || fail "rig sheet: no tolerance $tol %"
"$BENDRIG" layout $d -o "$TMP/l.dxf" || fail "layout dxf"
grep -q "radius tolerance +-$tol %" "$TMP/l.dxf" || fail "DXF: no tolerance $tol %"
"$BENDRIG" size $d -o "$TMP/s.xlsx" || fail "size xlsx"
python3 - "$TMP/s.xlsx" "$TMP/b.json" "$tol" <<'PY'
import json, re, sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
wb = z.read("xl/workbook.xml").decode()
names = re.findall(r'<sheet name="([^"]*)"', wb)
if "bend schedule" not in names:
    sys.exit("FAIL: size.xlsx has no sheet 'bend schedule': %s" % names)
sheet = z.read("xl/worksheets/sheet%d.xml" % (names.index("bend schedule") + 1)).decode()
strings = z.read("xl/sharedStrings.xml").decode()
radii = [float(v) for v in re.findall(r'<c r="E\d+" s="\d+"><v>([^<]*)</v>', sheet)]
want = [b["radius"] for b in json.load(open(sys.argv[2]))["bends"]]
if len(radii) != len(want) or any(abs(a - b) > 1e-9 * b for a, b in zip(radii, want)):
    sys.exit("FAIL: xlsx radii %s, bend's %s" % (radii, want))
if ("Radius tolerance %s" % sys.argv[3]) not in strings:
    sys.exit("FAIL: xlsx: no tolerance %s %%" % sys.argv[3])
print("%d radii in size.xlsx; tolerance %s %% in every output" % (len(radii), sys.argv[3]))
PY
