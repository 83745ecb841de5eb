# The DXF the shop opens (layout --format dxf): its header extents hold every
# TEXT (each taken as wide as 0.9 x its height per character, wider than
# R12's txt and simplex glyphs), it states its unit in a note, and it carries
# the bend schedule: one row per bend of `bend --format json` with the
# radius in mm; balloons (a CIRCLE with its number centred, 72 = 1) tie the
# parts list to the bent pipe, transition, horizontal pipe, chain, pulleys,
# mass block and winch (parts 1-5, 8, 11, 17).  Parsed here on its own (group code / value pairs).
set -u
fail() { echo "FAIL: $*"; exit 1; }
d=../../designs/c47-buildup.yaml
"$BENDRIG" layout $d --format dxf -o "$TMP/a.dxf" || fail "layout --format dxf"
"$BENDRIG" bend $d --format json >"$TMP/b.json" || fail "bend --format json"
python3 - "$TMP/a.dxf" "$TMP/b.json" <<'PY' || exit 1
import json, sys
lines = open(sys.argv[1]).read().split("\n")
pairs = [(lines[i].strip(), lines[i + 1].strip()) for i in range(0, len(lines) - 1, 2)]
hdr = {}
for i, (c, v) in enumerate(pairs):
    if v in ("$EXTMIN", "$EXTMAX"):
        hdr[v] = (float(pairs[i + 1][1]), float(pairs[i + 2][1]))
texts, cur = [], None
for c, v in pairs:
    if c == "0":
        cur = {} if v == "TEXT" else None
        if cur is not None:
            texts.append(cur)
    elif cur is not None:
        cur.setdefault(c, v)
(x0, y0), (x1, y1) = hdr["$EXTMIN"], hdr["$EXTMAX"]
bad = 0
for t in texts:
    x, y, h, s = float(t["10"]), float(t["20"]), float(t["40"]), t["1"]
    if not (x0 <= x and x + 0.9 * h * len(s) <= x1 and y0 <= y and y + h <= y1):
        print("FAIL: text '%s' at (%.0f, %.0f) leaves the extents %s" % (s, x, y, hdr)); bad += 1
strs = [t["1"] for t in texts]
if not any("1 drawing unit = 1 mm" in s for s in strs):
    print("FAIL: no unit note"); bad += 1
b = json.load(open(sys.argv[2]))
for k, e in enumerate(b["bends"]):
    if "%.0f" % (e["radius"] * 1000) not in strs:
        print("FAIL: bend %d's radius %.0f mm is not in the DXF" % (k + 1, e["radius"] * 1000)); bad += 1
if not any(s.startswith("Bend schedule (LRA)") for s in strs):
    print("FAIL: no bend schedule heading"); bad += 1
if not any(s.startswith("radius tolerance +-") for s in strs):
    print("FAIL: no radius tolerance"); bad += 1
balloons = {t["1"] for t in texts if t.get("72") == "1"}
for n in ("1", "2", "3", "4", "5", "8", "11", "17"):
    if n not in balloons:
        print("FAIL: no balloon %s" % n); bad += 1
print("%d texts inside the extents %s; %d bends" % (len(texts), hdr, len(b["bends"])))
sys.exit(1 if bad else 0)
PY
