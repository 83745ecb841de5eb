#!/usr/bin/env python3
"""Read a `bendrig layout --format dxf` file back without bendrig's code and check it.

usage: dxf-roundtrip.py FILE.dxf SIZE.json FIELD_PIPE CHAIN_PIPE

SIZE.json is `bendrig size DESIGN --format json` (the sizing behind size.csv,
at full precision).  Checks, independently of src/dxf.c:
  - well-formed DXF: code/value line pairs, integer codes, SECTION/ENDSEC
    balanced, HEADER with $ACADVER AC1009 and $INSUNITS 4, a LAYER table
    naming every layer used, every POLYLINE closed by SEQEND, ends with EOF;
  - the bent pipe's centre line (ARC and LINE on BENT_PIPE) is one continuous
    path: each entity starts where the last ended (0.001 mm), its length sums
    to the sizing's lab bent pipe length (lab_length, within 0.1 mm), and it
    ends at the sized profile's last (horizontal, -tvd) point (0.1 mm);
  - the chain blocks (closed 4-vertex POLYLINEs on CHAIN_BLOCKS): as many as
    the pair's sized blocks, each a rectangle whose long side is the sized
    block length (0.1 mm).
An ARC's length is r * (end - start) with the sweep taken counter-clockwise
(DXF's rule), its ends at centre + r (cos a, sin a).
Also parses the file with ezdxf when it is installed (never required).
Prints one line per check and exits 1 on the first failure.
"""
import json
import math
import sys


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def pairs(path):
    with open(path) as f:
        lines = f.read().split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    if len(lines) % 2:
        fail("odd number of lines: not code/value pairs")
    out = []
    for i in range(0, len(lines), 2):
        try:
            code = int(lines[i])
        except ValueError:
            fail("line %d: group code %r is not an integer" % (i + 1, lines[i]))
        out.append((code, lines[i + 1].strip()))
    return out


def entities_of(ps):
    """Split the pairs into entities: [(type, {code: [values]})], with section checks."""
    depth, sections, ents, cur = 0, [], [], None
    for k, (code, val) in enumerate(ps):
        if code != 0:
            if cur is not None:
                cur[1].setdefault(code, []).append(val)
            continue
        if val == "SECTION":
            if depth:
                fail("nested SECTION")
            depth = 1
            sections.append(ps[k + 1][1])
            cur = None
            continue
        if val == "ENDSEC":
            if depth != 1:
                fail("ENDSEC without SECTION")
            depth = 0
            cur = None
            continue
        if val == "EOF":
            if k != len(ps) - 1:
                fail("EOF before the end")
            if depth:
                fail("EOF inside a section")
            return sections, ents
        cur = (val, {}, sections[-1] if sections else None)
        ents.append(cur)
    fail("no EOF")


def f(e, code, i=0):
    return float(e[1][code][i])


def main():
    dxf, sizejson, field, chain_pipe = sys.argv[1:5]
    ps = pairs(dxf)
    sections, ents = entities_of(ps)
    if sections != ["HEADER", "TABLES", "ENTITIES"]:
        fail("sections %s" % sections)
    hdr = [v for c, v in ps[: [v for c, v in ps].index("ENDSEC")]]
    if "$ACADVER" not in hdr or hdr[hdr.index("$ACADVER") + 1] != "AC1009":
        fail("$ACADVER is not AC1009")
    if "$INSUNITS" not in hdr or hdr[hdr.index("$INSUNITS") + 1] != "4":
        fail("$INSUNITS is not 4 (mm)")
    layers = {e[1][2][0] for e in ents if e[0] == "LAYER"}
    body = [e for e in ents if e[2] == "ENTITIES"]
    used = {e[1][8][0] for e in body}
    if not used <= layers:
        fail("layers used but not in the LAYER table: %s" % (used - layers))
    open_poly = False
    for e in body:
        if e[0] == "POLYLINE":
            if open_poly:
                fail("POLYLINE inside a POLYLINE")
            open_poly = True
        elif e[0] == "SEQEND":
            open_poly = False
        elif e[0] == "VERTEX" and not open_poly:
            fail("VERTEX outside a POLYLINE")
    if open_poly:
        fail("POLYLINE without SEQEND")
    print("ok: well-formed R12, mm, %d entities, layers %s" % (len(body), sorted(used)))

    size = json.load(open(sizejson))
    cand = [c for c in size["candidates"] if c["pipe"] == field][0]
    ch = [c for c in cand["lab"]["chains"] if c["pipe"] == chain_pipe][0]

    # the bent pipe's centre line, in file order
    total, last, n = 0.0, None, 0
    for e in body:
        if e[1][8][0] != "BENT_PIPE" or e[0] not in ("LINE", "ARC"):
            continue
        if e[0] == "LINE":
            a = (f(e, 10), f(e, 20))
            b = (f(e, 11), f(e, 21))
            total += math.hypot(b[0] - a[0], b[1] - a[1])
        else:
            cx, cy, r = f(e, 10), f(e, 20), f(e, 40)
            a0, a1 = math.radians(f(e, 50)), math.radians(f(e, 51))
            sweep = (a1 - a0) % (2 * math.pi)
            total += r * sweep
            p0 = (cx + r * math.cos(a0), cy + r * math.sin(a0))
            p1 = (cx + r * math.cos(a1), cy + r * math.sin(a1))
            # the path runs either way along the arc: pick the end that continues it
            if last is not None and math.dist(p1, last) < math.dist(p0, last):
                p0, p1 = p1, p0
            a, b = p0, p1
        if last is not None and math.dist(a, last) > 1e-3:
            fail("centre line breaks at entity %d: %s vs %s" % (n, a, last))
        last, n = b, n + 1
    want = size["lab_length"] * 1000
    if abs(total - want) > 0.1:
        fail("centre line %.4f mm, lab bent pipe %.4f mm" % (total, want))
    print("ok: bent pipe centre line %.4f mm in %d LINE/ARC = lab length %.4f mm" % (total, n, want))
    end = (size["profile"]["horizontal"][-1] * 1000, -size["profile"]["tvd"][-1] * 1000)
    if math.dist(last, end) > 0.1:
        fail("centre line ends at %s, profile at %s" % (last, end))
    print("ok: ends at (%.3f, %.3f) mm = profile (horizontal, -tvd)" % last)

    # chain blocks: closed rectangles of the block length
    blocks, cur = [], None
    for e in body:
        if e[0] == "POLYLINE" and e[1][8][0] == "CHAIN_BLOCKS":
            if int(e[1][70][0]) & 1 != 1:
                fail("block polyline not closed")
            cur = []
            blocks.append(cur)
        elif e[0] == "VERTEX" and cur is not None:
            cur.append((f(e, 10), f(e, 20)))
        elif e[0] == "SEQEND":
            cur = None
    if len(blocks) != ch["blocks"]:
        fail("%d blocks drawn, %d sized" % (len(blocks), ch["blocks"]))
    want = ch["block_length"] * 1000
    for k, v in enumerate(blocks):
        if len(v) != 4:
            fail("block %d has %d vertices" % (k, len(v)))
        sides = sorted(math.dist(v[i], v[(i + 1) % 4]) for i in range(4))
        diag = (math.dist(v[0], v[2]), math.dist(v[1], v[3]))
        if abs(sides[3] - want) > 0.1 or abs(sides[2] - want) > 0.1:
            fail("block %d long sides %.4f %.4f mm, sized %.4f mm" % (k, sides[2], sides[3], want))
        if abs(diag[0] - diag[1]) > 1e-3:
            fail("block %d is not a rectangle" % k)
    print("ok: %d blocks, each %.4f mm long (sized %.4f mm)" % (len(blocks), sides[3], want))

    try:
        import ezdxf
    except ImportError:
        print("skip: ezdxf not installed")
        return
    doc = ezdxf.readfile(dxf)
    n = len(doc.modelspace().query("LINE ARC"))
    print("ok: ezdxf %s reads it (%d LINE/ARC)" % (ezdxf.__version__, n))


main()
