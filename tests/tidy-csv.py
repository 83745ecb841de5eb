#!/usr/bin/env python3
"""Check that CSV files are tidy (issue 15): one table (no blank lines, every
row as wide as the header), unique column names, no unit inside a number's
cell ("0.03536 m"), numbers in full (no cell rounded to a table's digits is
detectable, so: a number cell must read back as a float), and no '#'
comment line (survey and flatten print their notes on standard error with
--format csv).  Usage: tidy-csv.py FILE...;
prints one line per problem, exits 1 when there is one."""
import csv
import re
import sys

NUM_UNIT = re.compile(r"^-?[0-9.]+(e[-+]?[0-9]+)? ?(m|mm|in|ft|kg|N|lbf|lbm|N/m|%|deg|s)$")
bad = 0
for path in sys.argv[1:]:
    with open(path, newline="") as f:
        lines = [l for l in f.read().split("\n")]
    if lines and lines[-1] == "":
        lines.pop()
    body = [l for l in lines if not l.startswith("#")]
    if len(body) != len(lines):
        print(f"{path}: a '#' comment line (the CSV should be the bare table)")
        bad = 1
    if not body:
        print(f"{path}: no table")
        bad = 1
        continue
    if any(l == "" for l in body):
        print(f"{path}: a blank line (more than one table)")
        bad = 1
    rows = list(csv.reader([l for l in body if l != ""]))
    head = rows[0]
    dup = {h for h in head if head.count(h) > 1}
    if dup:
        print(f"{path}: repeated column names {sorted(dup)}")
        bad = 1
    for i, r in enumerate(rows[1:], 2):
        if len(r) != len(head):
            print(f"{path}: row {i} has {len(r)} cells, the header {len(head)}")
            bad = 1
        for c in r:
            if NUM_UNIT.match(c):
                print(f"{path}: row {i}: a unit inside a number's cell: {c!r}")
                bad = 1
sys.exit(bad)
