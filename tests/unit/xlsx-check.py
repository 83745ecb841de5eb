#!/usr/bin/env python3
"""Reads bendrig's size.xlsx back on its own (zipfile and the sheet XML, no
spreadsheet library) for tests/cli/size-xlsx*.sh (issue 15).

  xlsx-check.py cached XLSX SIZE.CSV SIZE.JSON
      The factor (the defined name 'factor'), every counterweight and every
      lab stiffness on sheet 'sizing' are formula cells (<f>) whose cached
      value (<v>) is the CSV's (JSON's for the factor) value.  libxlsxwriter
      1.1.4 writes a cached number with 16 significant digits (%.16G), so
      the check is exact against the CSV's double printed that way, and the
      difference from the double itself is reported (at most 5e-16
      relative).
  xlsx-check.py recalc XLSX [NAME=VALUE ...]
      Sets the named input cells, strips every cached formula value, has
      LibreOffice (soffice --headless, its own profile set to recalculate
      on load) recalculate and save the workbook, and prints the
      recalculated 'sizing' rows 'counterweight' and 'lab stiffness' per
      pipe as CSV ("pipe,counterweight,K lab").  Without NAME=VALUE it
      also compares every recalculated formula with the cached value and
      prints the worst relative difference (failing above RECALC_TOL).  Exit 77 when soffice is absent.
  xlsx-check.py compare RECALC.CSV SIZE.CSV TOL
      The recalculated counterweights and lab stiffnesses agree with a
      size CSV to TOL relative.
"""
import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile

# LibreOffice 7.4 saves a recalculated number with 15 significant digits (up to 5e-15
# relative from the double it computed); the sheet's degrees -> RADIANS() add an ulp or so.
RECALC_TOL = 1e-13
NS = "{http://schemas.openxmlformats.org/spreadsheetml/2006/main}"


def col_index(ref):
    letters = re.match(r"[A-Z]+", ref).group(0)
    n = 0
    for ch in letters:
        n = n * 26 + ord(ch) - 64
    return n - 1


def col_name(c):
    s = ""
    c += 1
    while c:
        c, m = divmod(c - 1, 26)
        s = chr(65 + m) + s
    return s


def read_book(path):
    """{sheet name: {(row, col): (formula or None, value text or None, type)}}, names."""
    import xml.etree.ElementTree as ET
    z = zipfile.ZipFile(path)
    shared = []
    if "xl/sharedStrings.xml" in z.namelist():
        for si in ET.fromstring(z.read("xl/sharedStrings.xml")).iter(NS + "si"):
            shared.append("".join(t.text or "" for t in si.iter(NS + "t")))
    wb = ET.fromstring(z.read("xl/workbook.xml"))
    rels = ET.fromstring(z.read("xl/_rels/workbook.xml.rels"))
    target = {r.get("Id"): r.get("Target") for r in rels}
    rid = "{http://schemas.openxmlformats.org/officeDocument/2006/relationships}id"
    sheets, files = {}, {}
    for s in wb.iter(NS + "sheet"):
        f = target[s.get(rid)]
        f = f if f.startswith("xl/") else "xl/" + f.lstrip("/")
        files[s.get("name")] = f
        cells = {}
        for c in ET.fromstring(z.read(f)).iter(NS + "c"):
            ref = c.get("r")
            row = int(re.search(r"[0-9]+", ref).group(0)) - 1
            fe, ve = c.find(NS + "f"), c.find(NS + "v")
            v = ve.text if ve is not None else None
            if c.get("t") == "s" and v is not None:
                v = shared[int(v)]
            elif c.get("t") == "inlineStr":
                v = "".join(t.text or "" for t in c.iter(NS + "t"))
            cells[(row, col_index(ref))] = (fe.text if fe is not None else None, v, c.get("t"))
        sheets[s.get("name")] = cells
    names = {}
    for dn in wb.iter(NS + "definedName"):
        m = re.match(r"'?([^'!]+)'?!\$?([A-Z]+)\$?([0-9]+)$", dn.text or "")
        if m:
            names[dn.get("name")] = (m.group(1), int(m.group(3)) - 1, col_index(m.group(2)))
    return sheets, names, files


def rows_named(cells, prefix):
    return sorted(r for (r, c), (f, v, t) in cells.items() if c == 0 and v and v.startswith(prefix))


def pipe_columns(cells):
    """{pipe name: column} from the per-pipe header row of sheet 'sizing'."""
    r = rows_named(cells, "Per candidate pipe")[0]
    return {v: c for (rr, c), (f, v, t) in cells.items() if rr == r and c >= 2 and v}


def per_pipe(cells, prefix):
    rows = rows_named(cells, prefix)
    if len(rows) != 1:
        sys.exit("sheet 'sizing': want one row '%s...', got %d" % (prefix, len(rows)))
    return rows[0]


def cmd_cached(xlsx, size_csv, size_json):
    import json
    sheets, names, _ = read_book(xlsx)
    s = sheets["sizing"]
    want = list(csv.DictReader(open(size_csv)))
    factor = json.load(open(size_json))["factor"]
    checks = []
    sh, r, c = names["factor"]
    checks.append(("factor", s[(r, c)], factor))
    cols = pipe_columns(s)
    rc, rk = per_pipe(s, "counterweight"), per_pipe(s, "lab stiffness")
    for row in want:
        col = cols[row["pipe"]]
        checks.append(("counterweight " + row["pipe"], s[(rc, col)], float(row["counterweight [kg]"])))
        checks.append(("K lab " + row["pipe"], s[(rk, col)], float(row["K lab [N/m]"])))
    worst = 0.0
    for what, (f, v, t), x in checks:
        if not f:
            sys.exit("%s: not a formula cell" % what)
        if v != "%.16G" % x:
            sys.exit("%s: cached %s, want %.16G (%r)" % (what, v, x, x))
        worst = max(worst, abs(float(v) - x) / abs(x) if x != 0 else abs(float(v)))
        print("ok %s: =%s cached %s (%r)" % (what, f, v, x))
    if worst > 5e-16:
        sys.exit("cached values differ from the doubles by %g relative" % worst)
    print("%d formula cells, cached = the CSV's double to %.2g relative" % (len(checks), worst))


def soffice_recalc(src, dst_dir, tmp):
    prof = os.path.join(tmp, "profile", "user")
    os.makedirs(prof)
    with open(os.path.join(prof, "registrymodifications.xcu"), "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<oor:items '
                'xmlns:oor="http://openoffice.org/2001/registry" '
                'xmlns:xs="http://www.w3.org/2001/XMLSchema" '
                'xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">\n'
                '<item oor:path="/org.openoffice.Office.Calc/Formula/Load">'
                '<prop oor:name="OOXMLRecalcMode" oor:op="fuse"><value>0</value></prop></item>\n'
                '</oor:items>\n')
    subprocess.run(["soffice", "-env:UserInstallation=file://" + os.path.join(tmp, "profile"),
                    "--headless", "--convert-to", "xlsx", "--outdir", dst_dir, src],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=300)
    return os.path.join(dst_dir, os.path.basename(src))


def cmd_recalc(xlsx, sets):
    if shutil.which("soffice") is None:
        print("soffice not installed: skipped")
        sys.exit(77)
    sheets, names, files = read_book(xlsx)
    tmp = tempfile.mkdtemp()
    edits = {}
    for kv in sets:
        name, value = kv.split("=", 1)
        sh, r, c = names[name]
        cell = "%s%d" % (col_name(c), r + 1)
        edits.setdefault(files[sh], []).append((cell, value))
    src = os.path.join(tmp, "in.xlsx")
    zi, zo = zipfile.ZipFile(xlsx), zipfile.ZipFile(src, "w", zipfile.ZIP_DEFLATED)
    for it in zi.infolist():
        d = zi.read(it.filename)
        if it.filename.startswith("xl/worksheets/"):
            d = re.sub(rb"(</f>)<v>[^<]*</v>", rb"\1", d)  # no cached values left
            for cell, value in edits.get(it.filename, []):
                d, n = re.subn(rb'(<c r="' + cell.encode() + rb'"[^>]*>)<v>[^<]*</v>',
                               rb"\g<1><v>" + value.encode() + rb"</v>", d)
                if n != 1:
                    sys.exit("cell %s of %s not found" % (cell, it.filename))
        zo.writestr(it, d)
    zo.close()
    out = os.path.join(tmp, "out")
    os.makedirs(out)
    new, _, _ = read_book(soffice_recalc(src, out, tmp))
    if not sets:
        worst, n = 0.0, 0
        for sh, cells in sheets.items():
            for k, (f, v, t) in cells.items():
                if not f:
                    continue
                a, b = float(v), float(new[sh][k][1])
                n += 1
                rel = abs(a - b) / abs(a) if a != b else 0.0
                if rel > worst:
                    worst, wk = rel, (sh, k, f, a, b)
        print("# %d formulas recalculated, worst relative difference %.3g%s" %
              (n, worst, " at %r" % (wk,) if worst else ""), file=sys.stderr)
        if worst > RECALC_TOL:
            sys.exit("recalculated formulas differ from the cached values by %g > %g" %
                     (worst, RECALC_TOL))
    s = new["sizing"]
    cols = pipe_columns(s)
    rc, rk = per_pipe(s, "counterweight"), per_pipe(s, "lab stiffness")
    print("pipe,counterweight,K lab")
    for p, col in sorted(cols.items(), key=lambda kv: kv[1]):
        print("%s,%s,%s" % (p, s[(rc, col)][1], s[(rk, col)][1]))
    shutil.rmtree(tmp, ignore_errors=True)


def cmd_compare(got_csv, size_csv, tol):
    got = {r["pipe"]: r for r in csv.DictReader(open(got_csv))}
    want = list(csv.DictReader(open(size_csv)))
    worst = 0.0
    for w in want:
        g = got[w["pipe"]]
        for gk, wk in (("counterweight", "counterweight [kg]"), ("K lab", "K lab [N/m]")):
            a, b = float(g[gk]), float(w[wk])
            rel = abs(a - b) / abs(b) if b != 0 else abs(a)
            worst = max(worst, rel)
            if rel > tol:
                sys.exit("%s %s: recalculated %r, bendrig %r (%.3g relative > %g)" %
                         (w["pipe"], gk, a, b, rel, tol))
    print("%d pipes agree to %.3g relative (tolerance %g)" % (len(want), worst, tol))


if __name__ == "__main__":
    a = sys.argv[1:]
    if a and a[0] == "cached" and len(a) == 4:
        cmd_cached(*a[1:])
    elif a and a[0] == "recalc" and len(a) >= 2:
        cmd_recalc(a[1], a[2:])
    elif a and a[0] == "compare" and len(a) == 4:
        cmd_compare(a[1], a[2], float(a[3]))
    else:
        sys.exit(__doc__)
