# bendrig sweep (issue 16): a drawn value the design refuses is data, not a
# failed study.  normal(0.25, 0.2) draws friction below 0 (or above 1) now
# and then: those cases' lines carry "error" and no results, every other
# line is written, and the exit status (3) says that not every case ran.
# Which cases are refused follows from their own drawn values (0 <= mu <= 1
# is the key's range); --summary leaves them out of the outputs (n) but
# keeps every draw in the key's row; the table gains an error column.  A key
# the design refuses even at the distribution's mean is an input error:
# exit 3, nothing written.  Every JSON line, summary lines too, carries the
# provenance (design, seed of the draws).
set -eu
D=../../designs/c47-buildup.yaml
S="--sample field.friction=normal(0.25,0.2) --samples 50 --seed 3"
rc=0
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $S -j 2 >"$TMP/cases.jsonl" 2>"$TMP/err" || rc=$?
[ "$rc" -eq 3 ]
grep -qx "bendrig: sweep: 4 of 50 cases did not run: the design refuses the value drawn for them; their lines say why" "$TMP/err"
rc=0
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $S --summary >"$TMP/summary.jsonl" 2>/dev/null || rc=$?
[ "$rc" -eq 3 ]
rc=0
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $S --format csv >"$TMP/cases.csv" 2>/dev/null || rc=$?
[ "$rc" -eq 3 ]
python3 - "$TMP" <<'PY'
import csv, json, sys
tmp = sys.argv[1]
cases = [json.loads(l) for l in open(tmp + "/cases.jsonl")]
assert len(cases) == 50
bad = [c["case"] for c in cases if not 0 <= c["set"]["field.friction"] <= 1]
assert bad == [8, 18, 46, 47], bad
for c in cases:
    assert c["provenance"]["seed"] == 3
    assert c["provenance"]["design"]["path"].endswith("designs/c47-buildup.yaml")
    if c["case"] in bad:
        assert c["error"].startswith("friction must be between 0 and 1, got '-"), c
        assert "lab" not in c and "pass" not in c
    else:
        assert "error" not in c and c["pairs"] == 25
summ = {s["key"]: s for s in map(json.loads, open(tmp + "/summary.jsonl"))}
assert summ["field.friction"]["n"] == 50
assert summ["lab.upper"]["n"] == 46 and summ["pass"]["n"] == 46
up = [c["lab"]["upper"] for c in cases if "lab" in c]
assert abs(summ["lab.upper"]["mean"] - sum(up) / len(up)) <= 1e-9 * summ["lab.upper"]["mean"]
assert all(s["provenance"]["seed"] == 3 for s in summ.values())
rows = list(csv.DictReader(open(tmp + "/cases.csv")))
assert len(rows) == 50 and "error" in rows[0]
assert [int(r["case"]) for r in rows if r["error"]] == bad
assert all(r["lab upper [N]"] == "" for r in rows if r["error"])
PY
rc=0
"$BENDRIG" sweep $D --sample 'field.frction=normal(0.25,0.03)' --samples 3 >"$TMP/out" 2>"$TMP/err" || rc=$?
[ "$rc" -eq 3 ]
[ ! -s "$TMP/out" ]
grep -qx "bendrig: --sample field.frction=normal(0.25,0.03) (mean 0.25): error: unknown key 'frction' in field (did you mean 'friction'?)" "$TMP/err"
