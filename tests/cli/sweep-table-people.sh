# sweep --format table is for people: the case table shows the factor to
# 0.01, the counterweight to 0.1 kg and the forces to 1 N (the JSON's full
# values rounded here, not by the program), and --summary --format table
# shows about four significant digits per row with a unit column; CSV keeps
# every digit (the JSON's values, exactly).
set -eu
D=../../designs/c47-buildup.yaml
V='--vary field.friction=0.15:0.35:0.1 -j 1'
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $V >"$TMP/cases.jsonl"
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $V --format table >"$TMP/cases.txt"
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $V --format csv >"$TMP/cases.csv"
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $V --summary --format table >"$TMP/summary.txt"
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $V --summary >"$TMP/summary.jsonl"
python3 - "$TMP" <<'PY'
import csv, json, re, sys
tmp = sys.argv[1]
cases = [json.loads(l) for l in open(tmp + "/cases.jsonl")]
lines = open(tmp + "/cases.txt").read().splitlines()
head = re.split(r"\s{2,}", lines[0].strip())
assert head[6:11] == ["factor [-]", "counterweight [kg]", "lab lower [N]", "lab upper [N]",
                      "lab normal [N]"], head
for c, line in zip(cases, lines[1:]):
    cell = re.split(r"\s{2,}", line.strip())
    assert cell[6] == "%.2f" % c["factor"], (cell[6], c["factor"])
    assert cell[7] == "%.1f" % c["counterweight"], (cell[7], c["counterweight"])
    assert cell[8:11] == ["%.0f" % c["lab"][k] for k in ("lower", "upper", "normal")], cell
rows = list(csv.DictReader(open(tmp + "/cases.csv")))
for c, r in zip(cases, rows):
    assert float(r["counterweight [kg]"]) == c["counterweight"]
    assert float(r["lab upper [N]"]) == c["lab"]["upper"]
summ = {s["key"]: s for s in map(json.loads, open(tmp + "/summary.jsonl"))}
lines = open(tmp + "/summary.txt").read().splitlines()
assert lines[0].split() == ["key", "unit", "n", "mean", "sd", "min", "q05", "q50", "q95", "max"]
for line in lines[1:]:
    cell = line.split()
    s = summ[cell[0]]
    assert cell[1] == s["unit"], (cell, s["unit"])
    keys = ("mean", "sd", "min", "q05", "q50", "q95", "max")
    dec = {len(t.split(".")[1]) if "." in t else 0 for t in cell[3:]}
    assert len(dec) == 1, cell  # one number of decimals per row: the column aligns
    dec = dec.pop()
    for k, text in zip(keys, cell[3:]):
        # each shown number is the JSON's rounded to the shown decimals
        assert abs(float(text) - s[k]) <= 0.5 * 10 ** -dec + 1e-12, (cell[0], k, text, s[k])
    # the row's largest magnitude has four significant digits (whole numbers from 1000 on)
    big = max(cell[3:], key=lambda t: abs(float(t)))
    sig = len(big.replace("-", "").replace(".", "").lstrip("0"))
    assert sig == 4 or (dec == 0 and abs(float(big)) >= 1000), (cell[0], big)
assert summ["counterweight"]["unit"] == "kg" and summ["lab.lower"]["unit"] == "N"
print("sweep tables: people's precision, units; CSV full")
PY
