# size.xlsx: what looks like a formula follows an edit, what does not says so
# (issue 31, item 8), read back from the sheet XML (tests/unit/xlsx-check.py):
# - the input "youngs" (Young's modulus for pipes without their own) feeds the
#   E cell of every such pipe (a formula =youngs), so editing it moves K and
#   K lab as --set field.youngs_modulus does; a pipe with its own E keeps it
#   as an input;
# - with the soft-string model the field upper and normal forces are
#   bendrig's values (grey), so the lab upper and normal forces built on them
#   are values too, labelled "does not follow an edit" (they were black
#   formulas that stayed at 2270.4 N after a friction edit 0.25 -> 0.30);
#   with the chord model they are formulas;
# - numbers without a fixed format show at most 7 decimals ("0.0######",
#   not "General", which shows up to 15 digits past the column);
# - the label column is as wide as its longest quantity label (notes may
#   spill, labels never hide under their units).
# With LibreOffice (soffice), the recalculated K lab after youngs = 2e11 Pa
# is --set field.youngs_modulus=200000 MPa's.
set -eu
py="$srcdir/tests/unit/xlsx-check.py"
d=../../designs/c47-buildup.yaml
"$BENDRIG" size "$d" -o "$TMP/s.xlsx"
"$BENDRIG" size "$d" --model chord -o "$TMP/c.xlsx"
python3 - "$py" "$TMP/s.xlsx" "$TMP/c.xlsx" <<'EOF'
import importlib.util, re, sys, zipfile
spec = importlib.util.spec_from_file_location("xc", sys.argv[1])
xc = importlib.util.module_from_spec(spec)
spec.loader.exec_module(xc)
def fail(msg):
    sys.exit("FAIL: " + msg)
for path, model in ((sys.argv[2], "soft-string"), (sys.argv[3], "chord")):
    sheets, names, files = xc.read_book(path)
    s = sheets["sizing"]
    cols = xc.pipe_columns(s)
    e = xc.per_pipe(s, "Young's modulus of the pipe")
    kinds = {p: s[(e, c)][0] for p, c in cols.items()}
    if not any(f == "youngs" for f in kinds.values()):
        fail("%s: no pipe's E is =youngs: %r" % (model, kinds))
    for p, c in cols.items():
        f, v, t = s[(e, c)]
        if f not in (None, "youngs"):
            fail("%s: E of %s is %r" % (model, p, f))
    for what in ("lab upper force", "lab normal force"):
        r = xc.per_pipe(s, what)
        label = s[(r, 0)][1]
        formulas = [s[(r, c)][0] for c in cols.values()]
        if model == "soft-string" and (any(formulas) or "does not follow an edit" not in label):
            fail("%s: '%s' row: %r, %r" % (model, what, label, formulas))
        if model == "chord" and not all(formulas):
            fail("%s: '%s' row is not formulas: %r" % (model, what, formulas))
    # rows with a unit cell (column B): the labels of quantities, not the notes
    longest = max(len(v) for (r, c), (f, v, t) in s.items() if c == 0 and v and (r, 1) in s)
    xml = zipfile.ZipFile(path).read(files["sizing"]).decode()
    m = re.search(r'<col min="1" max="1" width="([0-9.]+)"', xml)
    if not m or float(m.group(1)) < longest:
        fail("%s: label column %s wide, longest label %d" % (model, m and m.group(1), longest))
    styles = zipfile.ZipFile(path).read("xl/styles.xml").decode()
    if 'formatCode="0.0######"' not in styles:
        fail("%s: no bounded general format in styles.xml" % model)
print("# E formulas: %r" % kinds)
EOF
if command -v soffice >/dev/null 2>&1; then
    "$BENDRIG" size "$d" --set 'field.youngs_modulus=200000 MPa' --format csv >"$TMP/y.csv"
    python3 "$py" recalc "$TMP/s.xlsx" youngs=2e11 >"$TMP/ry.csv"
    python3 "$py" compare "$TMP/ry.csv" "$TMP/y.csv" 1e-13
fi
exit 0
