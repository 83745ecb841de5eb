#!/usr/bin/env python3
"""Check the report's Monte Carlo section against independent numbers
(tests/cli/report-monte-carlo.sh writes the files into DIR)."""
import csv
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mcstats import mean, quantile, sd  # noqa: E402

tmp = sys.argv[1]
rows = list(csv.DictReader(open(tmp + "/out/mc.csv")))
sweep = [json.loads(l) for l in open(tmp + "/sweep.jsonl")]
report = open(tmp + "/report.txt").read()
n = len(rows)
assert n == 40 and len(sweep) == 40, (n, len(sweep))


def close(a, b, rel, what):
    assert abs(a - b) <= rel * max(abs(a), abs(b), 1e-300), (what, a, b)


# 1. the samples are sweep's, same seed, same pair
for r, s in zip(rows, sweep):
    assert float(r["field.friction"]) == s["set"]["field.friction"], r["sample"]
    assert r["ran"] == "1" and "error" not in s
    assert (s["pipe"], s["chain"]) == ("2-3/8 DP 4.85", "2-7/8 DP 6.85")
    close(float(r["lab upper [N]"]), s["lab"]["upper"], 1e-12, "upper")
    assert int(r["pass"]) == int(s["recommended"])
    for law in ("thesis", "froude"):
        close(float(r[law + " peak error"]), s["fidelity"][law]["peak"], 1e-12, "peak")
        close(float(r[law + " rms error"]), s["fidelity"][law]["rms"], 1e-12, "rms")


def stats(x):
    return [mean(x), sd(x), quantile(x, 0.05), quantile(x, 0.50), quantile(x, 0.95)]


# 2. the report's table is python's statistics of mc.csv, to the printed digits
sec = report[report.index("Monte Carlo of the uncertain inputs"):]
sec = sec[:sec.index("Broomstick of the field string")]
mu = [float(r["field.friction"]) for r in rows]
up = [float(r["lab upper [N]"]) for r in rows]


def table_row(label):
    line = next(l for l in sec.splitlines() if l.strip().startswith(label))
    return [float(v) for v in re.findall(r"[-+]?\d+\.\d+", line[len(label) + line.index(label):])]


def check_row(label, want, digits, design=None):
    got = table_row(label)
    if design is not None:
        assert abs(got[0] - design) <= 0.5 * 10 ** -digits + 1e-9, (label, got[0], design)
        got = got[1:]
    assert len(got) == len(want), (label, got)
    for g, w in zip(got, want):
        assert abs(g - w) <= 0.5 * 10 ** -digits + 1e-9 * abs(w), (label, g, w)


size = {m: json.load(open("%s/size%s.json" % (tmp, m)))["candidates"][0] for m in ("0.24", "0.25", "0.26")}
assert all(c["pipe"] == "2-3/8 DP 4.85" for c in size.values())
f25 = size["0.25"]["lab"]["upper"]
check_row("lab upper force [N]", stats(up), 1, design=f25)
verify = {v["scaling"]: v for v in map(json.loads, open(tmp + "/verify.jsonl"))}
for law in ("thesis", "froude"):
    peak = [100 * float(r[law + " peak error"]) for r in rows]
    rms = [100 * float(r[law + " rms error"]) for r in rows]
    check_row("peak HKL error, %s [%%]" % law, stats(peak), 3,
              design=100 * verify[law]["error"]["peak"])
    check_row("RMS HKL error, %s [%%]" % law, stats(rms), 3,
              design=100 * verify[law]["error"]["rms"])
npass = sum(int(r["pass"]) for r in rows)
text = " ".join(sec.split())
m = re.search(r"The pair passes every check in (\d+) of the (\d+) samples that ran", text)
assert m and int(m.group(1)) == npass and int(m.group(2)) == n, (m and m.groups(), npass)
line = next(l for l in sec.splitlines() if "the pair passes every check [% of samples]" in l)
assert line.split()[-2:] == ["yes", "%.1f" % (100 * npass / n)], line
assert re.search(r"\d+\. Monte Carlo of the uncertain inputs", report)
assert "design %.0f N" % f25 in text, "the design's value marked"

# 3. closed form: linear in friction over the draws
f24, f26 = size["0.24"]["lab"]["upper"], size["0.26"]["lab"]["upper"]
dfdmu = (f26 - f24) / 0.02
d2f = (f26 - 2 * f25 + f24) / 0.01 ** 2
# to first order SD(F) = |F'| SD(mu); with the second-order term, the SD and the
# mean of the Taylor series F + F' (mu - 0.25) + F''/2 (mu - 0.25)^2 over the draws
taylor = [f25 + dfdmu * (v - 0.25) + 0.5 * d2f * (v - 0.25) ** 2 for v in mu]
close(sd(up), abs(dfdmu) * sd(mu), 0.025, "SD = |dF/dmu| SD(mu)")
close(sd(up), sd(taylor), 0.005, "SD = SD of the Taylor series")
close(mean(up), mean(taylor), 5e-4, "mean = mean of the Taylor series")
print("monte carlo report: %d samples = sweep's; table = python's statistics; SD %.2f N = "
      "|dF/dmu| %.1f N x SD(mu) %.5f" % (n, sd(up), abs(dfdmu), sd(mu)))
