# One rig: the bill (check.txt, check --format json), the report (pdftotext),
# the drawing (layout -o x.dxf), the sizing (size.csv, size-chains.csv,
# size --format json) describe the same assembly, for C-47, C-47 with --pair,
# Volve F-12, ISCWSA No. 1 and a design no pair of which passes:
#  - chain pipe, block count and length, spring count and rate, the one
#    counterweight to order and the wireline lengths are the same numbers;
#  - each billed wireline is at least its drawn length and at most that plus
#    the allowance (3 m), where "drawn" is measured here from the DXF's WIRES
#    layer (LINE, ARC and POLYLINE entities summed, split into the two wires
#    by which entities touch), not taken from bendrig's own figure;
#  - no file of the main job says nan or inf.
set -u
fail() { echo "FAIL: $*"; exit 1; }
command -v pdftotext >/dev/null || { echo "SKIP: no pdftotext"; exit 77; }

run_case() { # name design [--pair P]
    name=$1 design=$2
    shift 2
    out="$TMP/$name"
    "$BENDRIG" design "$design" -o "$out" "$@" >"$TMP/$name.stdout" 2>"$TMP/$name.stderr"
    rc=$?
    [ "$rc" -le 1 ] || fail "$name: design exit $rc: $(cat "$TMP/$name.stderr")"
    "$BENDRIG" layout "$design" -o "$out/layout.dxf" "$@" 2>/dev/null || fail "$name: layout"
    "$BENDRIG" size "$design" --format json >"$out/size.json" 2>/dev/null || fail "$name: size"
    "$BENDRIG" check "$design" --format json "$@" >"$out/check.json" 2>/dev/null
    [ $? -le 1 ] || fail "$name: check json"
    pdftotext -layout "$out/report.pdf" "$out/report.txt" || fail "$name: pdftotext"
    pdftotext -layout "$out/layout.pdf" "$out/layout.txt" || fail "$name: pdftotext layout"
    python3 - "$out" "$name" <<'EOF' || exit 1
import csv, json, math, re, sys, zipfile

out, name = sys.argv[1], sys.argv[2]
ALLOWANCE = 3.0  # lab.wireline_allowance's default; none of the designs sets it


def die(msg):
    print("FAIL: %s: %s" % (name, msg))
    sys.exit(1)


def near(a, b, tol, what):
    if abs(a - b) > tol:
        die("%s: %r vs %r" % (what, a, b))


# -- the bill of check.txt (aligned table: two or more blanks between cells)
text = open(out + "/check.txt").read()
m = re.search(r"\nbill of materials: (.+?) in the field, (.+?) chain.*\n", text)
m or die("check.txt has no bill")
field_pipe, chain_pipe = m.group(1), m.group(2)
bill = {}
for line in text[m.end():].split("\n")[1:]:
    if not line.strip():
        break
    cells = re.split(r"\s{2,}", line.strip(), maxsplit=3)
    bill[cells[0]] = (float(cells[1]), cells[2], cells[3] if len(cells) > 3 else "")
need = ["chain pipe", "rigid blocks (cut list)", "upper wireline", "lower wireline",
        "counterweight to order"]
for k in need:
    k in bill or die("bill lacks %r" % k)
[k for k in bill if "counterweight" in k and k not in
 ("counterweight to order", "counterweight sheaves")] and die("a second counterweight")
bill["chain pipe"][2].startswith(chain_pipe + " ") or die("chain pipe name")
nblock = int(bill["rigid blocks (cut list)"][0])
block_len = float(re.match(r"([0-9.]+) m each", bill["rigid blocks (cut list)"][2]).group(1))
nspring = int(bill["springs"][0]) if "springs" in bill else 0
rate = float(re.match(r"(\d+) N/m", bill["springs"][2]).group(1)) if nspring else None
cw = bill["counterweight to order"][0]
wires = {}
for w in ("upper", "lower"):
    q, unit, spec = bill[w + " wireline"]
    wires[w] = (q, float(re.search(r"drawn ([0-9.]+) m", spec).group(1)))

# -- check --format json: the same bill, full precision
cj = json.load(open(out + "/check.json"))
jb = {b["part"]: b for b in cj["bill"]}
near(jb["counterweight to order"]["quantity"], cw, 0.0005, "check.json counterweight")
near(jb["rigid blocks (cut list)"]["quantity"], nblock, 0, "check.json blocks")
for w in ("upper", "lower"):
    near(jb[w + " wireline"]["quantity"], wires[w][0], 0.0005, "check.json " + w + " wire")

# -- the report: every "counterweight to order" is the bill's, the bill page agrees
# a line may break after "/" (N/ m): join it
rep = re.sub(r"/ ", "/", re.sub(r"\s+", " ", open(out + "/report.txt").read()))
hits = re.findall(r"counterweight to order (\d+\.\d+) kg", rep)
len(hits) >= 2 or die("report names the counterweight to order %d times" % len(hits))
for h in hits:
    near(float(h), cw, 0.051, "report counterweight to order")
re.search(r"%d blocks? of %.3f m" % (nblock, block_len), rep) or die("report p1 blocks")
if nspring:
    re.search(r"%d springs of %d N/m" % (nspring, rate), rep) or die("report p1 springs")
for w in ("upper", "lower"):
    re.search(r"%s wireline %.2f m .{0,40}drawn %.2f m" % (w, wires[w][0], wires[w][1]), rep) \
        or die("report bill " + w + " wireline")
re.search(r"wirelines upper %.2f m and lower %.2f m" % (wires["upper"][0], wires["lower"][0]),
          rep) or die("report p1 wirelines")
rep.count(chain_pipe) or die("report names no chain pipe")

# -- the sheet (PDF) and the DXF: parts list and drawn wires
lay = re.sub(r"/ ", "/", re.sub(r"\s+", " ", open(out + "/layout.txt").read()))
re.search(r"upper %.2f m, lower %.2f m" % (wires["upper"][0], wires["lower"][0]), lay) \
    or die("layout.pdf wirelines")
re.search(r"%.1f kg" % cw, lay) or die("layout.pdf counterweight")

lines = open(out + "/layout.dxf").read().split("\n")
pairs = [(lines[i].strip(), lines[i + 1].strip()) for i in range(0, len(lines) - 1, 2)]
ents, cur = [], None
for code, val in pairs:
    if code == "0":
        cur = {"type": val, "pts": []}
        ents.append(cur)
    elif cur is not None:
        if code == "10":
            cur["pts"].append([float(val), None])
        elif code == "20":
            cur["pts"][-1][1] = float(val)
        else:
            cur[code] = val
texts = [e.get("1", "") for e in ents if e["type"] == "TEXT"]
alltext = " | ".join(texts)
re.search(r"Wirelines: upper %.2f m, lower %.2f m" % (wires["upper"][0], wires["lower"][0]),
          alltext) or die("DXF wirelines")
re.search(r"Mass block \(counterweight\): %.1f kg" % cw, alltext) or die("DXF counterweight")
re.search(r"%d blocks %s x %.3f m" % (nblock, re.escape(chain_pipe), block_len), alltext) \
    or die("DXF chain")
if nspring:
    re.search(r"%d springs %d N/m" % (nspring, rate), alltext) or die("DXF springs")

# WIRES entities (mm): a POLYLINE's vertices follow it as VERTEX entities
segs = []  # (length, end a, end b)
i = 0
while i < len(ents):
    e = ents[i]
    if e.get("8") != "WIRES":
        i += 1
        continue
    if e["type"] == "LINE":
        a = tuple(e["pts"][0])
        b = (float(e["11"]), float(e["21"]))
        segs.append((math.dist(a, b), a, b))
    elif e["type"] == "ARC":
        c, r = e["pts"][0], float(e["40"])
        t0, t1 = math.radians(float(e["50"])), math.radians(float(e["51"]))
        sweep = (t1 - t0) % (2 * math.pi)
        a = (c[0] + r * math.cos(t0), c[1] + r * math.sin(t0))
        b = (c[0] + r * math.cos(t1), c[1] + r * math.sin(t1))
        segs.append((r * sweep, a, b))
    elif e["type"] == "POLYLINE":
        pts = []
        i += 1
        while ents[i]["type"] == "VERTEX":
            pts.append(tuple(ents[i]["pts"][0]))
            i += 1
        segs.append((sum(math.dist(pts[k], pts[k + 1]) for k in range(len(pts) - 1)),
                     pts[0], pts[-1]))
        continue
    i += 1
# two wires: group the segments whose ends touch (within 1 mm)
group = list(range(len(segs)))
def root(k):
    while group[k] != k:
        k = group[k]
    return k
for p in range(len(segs)):
    for q in range(p):
        if min(math.dist(x, y) for x in segs[p][1:] for y in segs[q][1:]) < 1.0:
            group[root(p)] = root(q)
roots = sorted(set(root(k) for k in range(len(segs))))
len(roots) == 2 or die("DXF WIRES make %d wires, want 2" % len(roots))
drawn = []
for g in roots:
    members = [segs[k] for k in range(len(segs)) if root(k) == g]
    top = max(max(s[1][1], s[2][1]) for s in members)
    drawn.append((top, sum(s[0] for s in members) / 1000.0))
drawn.sort()  # the upper wire runs over the scaffold pulley: the highest point
measured = {"lower": drawn[0][1], "upper": drawn[1][1]}
for w in ("upper", "lower"):
    bought, said = wires[w]
    near(said, measured[w], 0.011, w + " wire: bill's drawn length vs the DXF's")
    bought >= measured[w] - 1e-6 or die("%s wire: buys %.2f m, drawn %.3f m" % (w, bought,
                                                                                measured[w]))
    bought <= measured[w] + ALLOWANCE + 0.011 or die("%s wire: buys %.2f m > drawn %.3f m + %g"
                                                     % (w, bought, measured[w], ALLOWANCE))

# -- the sizing's tables: the pair's chain layout and the spreadsheet's lower / g
rows = list(csv.DictReader(open(out + "/size-chains.csv")))
row = [r for r in rows if r["field pipe"] == field_pipe and r["chain pipe"] == chain_pipe]
row or die("size-chains.csv lacks the pair")
near(int(row[0]["blocks"]), nblock, 0, "size-chains.csv blocks")
near(float(row[0]["block [m]"]), block_len, 0.0005, "size-chains.csv block length")
if nspring:
    near(float(row[0]["spring [N/m]"]), rate, 0.5, "size-chains.csv spring")
size_rows = {r["pipe"]: r for r in csv.DictReader(open(out + "/size.csv"))}
sheet_cw = float(size_rows[field_pipe]["counterweight [kg]"])
re.search(r"spreadsheet's value: %.1f kg" % sheet_cw, rep) or die("report p1 lower / g")
sj = json.load(open(out + "/size.json"))
cand = [c for c in sj["candidates"] if c["pipe"]["name" if isinstance(c["pipe"], dict)
                                                  else None] == field_pipe] \
    if isinstance(sj["candidates"][0]["pipe"], dict) else \
    [c for c in sj["candidates"] if c["pipe"] == field_pipe]
cand or die("size.json lacks the field pipe")
near(cand[0]["lab"]["counterweight"], sheet_cw, 1e-9, "size.json lower / g")
ch = [c for c in cand[0]["lab"]["chains"] if c["pipe"] == chain_pipe][0]
near(ch["blocks"], nblock, 0, "size.json blocks")
near(ch["block_length"], block_len, 0.0005, "size.json block length")
if nspring:
    near(ch["springs"], nspring, 0, "size.json springs")
    near(ch["spring_stiffness"], rate, 0.5, "size.json spring")
for w in ("upper", "lower"):
    near(ch["wireline"][w]["length"], wires[w][0], 0.0005, "size.json " + w + " wire")

# -- no nan or inf anywhere
bad = re.compile(r"(?<![A-Za-z])(nan|inf|infinity)(?![A-Za-z])", re.I)
import os
for f in sorted(os.listdir(out)):
    p = out + "/" + f
    if f.endswith(".pdf"):
        continue  # read through their pdftotext .txt
    if f.endswith(".xlsx"):
        z = zipfile.ZipFile(p)
        body = " ".join(z.read(n).decode("utf-8", "replace") for n in z.namelist()
                        if n.endswith(".xml"))
        body = re.sub(r"<[^>]*>", " ", body)
    else:
        body = open(p, encoding="utf-8", errors="replace").read()
    hit = bad.search(body)
    if hit:
        die("%s says %r: ...%s..." % (f, hit.group(0), body[max(0, hit.start() - 60):hit.end() + 20]))
print("%s: %s with %s: %d x %.3f m, %d springs, %.2f kg, wires %.2f / %.2f m (drawn %.2f / %.2f)"
      % (name, field_pipe, chain_pipe, nblock, block_len, nspring, cw, wires["upper"][0],
         wires["lower"][0], measured["upper"], measured["lower"]))
EOF
}

run_case c47 ../../designs/c47-buildup.yaml
run_case c47-pair ../../designs/c47-buildup.yaml --pair '2-3/8 DP 4.85,3-1/2 DP 9.50'
grep -q 'bill of materials: 2-3/8 DP 4.85 in the field, 3-1/2 DP 9.50 chain' "$TMP/c47-pair/check.txt" \
    || fail "--pair: the bill is not of the pair"
run_case volve ../../designs/volve-f12-buildup.yaml
run_case iscwsa1 ../../designs/iscwsa1-buildup.yaml
run_case no-pass design/volve-no-pass.yaml
# the closest pair of a design no pair of which passes can be built: its blocks pass the drift
grep -q '^closest: .*4-1/2 DP 20.00 chain: FAIL' "$TMP/no-pass.stdout" || fail "no-pass: closest"
exit 0
