# bendrig sweep --sample (issue 16): 400 draws of uniform(8,12) m lab length
# and normal(0.25,0.02) friction.  Closed forms: the sample mean of the
# uniform is within 4 SD/sqrt(n) of 10 (SD = 4/sqrt(12)), of the normal
# within 4 x 0.02/sqrt(n) of 0.25, the sample SDs within 15 % of 4/sqrt(12)
# and 0.02.  The summary's quantiles of the factor (= 668 m / lab length,
# a known output) are those python computes from the cases' own lines
# (linear between order statistics, index (n - 1) p), and lie within 4
# standard errors of 668 / (12 - 4 p) (the quantile of 668/L for L uniform
# on 8..12; standard error of a sample p-quantile sqrt(p (1-p) / n) / f).
# The same seed gives the same draws on 1 or 2 workers; another seed others.
set -eu
D=../../designs/c47-buildup.yaml
S="--sample lab.bent_pipe_length=uniform(8,12)m --sample field.friction=normal(0.25,0.02) --samples 400"
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $S --seed 11 -j 2 >"$TMP/cases.jsonl"
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $S --seed 11 -j 1 >"$TMP/one.jsonl"
cmp "$TMP/cases.jsonl" "$TMP/one.jsonl"
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $S --seed 12 >"$TMP/other.jsonl"
if cmp -s "$TMP/cases.jsonl" "$TMP/other.jsonl"; then exit 1; fi
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $S --seed 11 --summary >"$TMP/summary.jsonl"
# shellcheck disable=SC2086
"$BENDRIG" sweep $D $S --seed 11 --summary --format csv >"$TMP/summary.csv"
python3 - "$TMP" "$srcdir/tests/unit" <<'PY'
import json, math, sys
tmp = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from mcstats import mean, quantile, sd
cases = [json.loads(l) for l in open(tmp + "/cases.jsonl")]
summ = {s["key"]: s for s in map(json.loads, open(tmp + "/summary.jsonl"))}
n = len(cases)
assert n == 400, n
length = [float(c["set"]["lab.bent_pipe_length"].split()[0]) for c in cases]
assert all(c["set"]["lab.bent_pipe_length"].endswith(" m") for c in cases)
mu = [c["set"]["field.friction"] for c in cases]
su = 4 / math.sqrt(12)
assert abs(mean(length) - 10) < 4 * su / math.sqrt(n), mean(length)
assert abs(mean(mu) - 0.25) < 4 * 0.02 / math.sqrt(n), mean(mu)
assert abs(sd(length) / su - 1) < 0.15 and abs(sd(mu) / 0.02 - 1) < 0.15
assert min(length) >= 8 and max(length) <= 12
for key, xs in (("lab.bent_pipe_length", length), ("field.friction", mu)):
    s = summ[key]
    assert s["n"] == n
    assert abs(s["mean"] - mean(xs)) <= 1e-9 * abs(mean(xs)), key
    assert abs(s["sd"] - sd(xs)) <= 1e-6 * sd(xs), key
factor = [c["factor"] for c in cases]
s = summ["factor"]
for p, q in ((0.05, "q05"), (0.50, "q50"), (0.95, "q95")):
    want = quantile(factor, p)
    assert abs(s[q] - want) <= 1e-8 * want, (q, s[q], want)
    # closed form: L uniform on 8..12, factor = 668 / L is decreasing in L
    lq = 12 - 4 * p
    se = math.sqrt(p * (1 - p) / n) * 4 * 668 / lq ** 2
    assert abs(s[q] - 668 / lq) < 4 * se, (q, s[q], 668 / lq, se)
assert abs(s["min"] - min(factor)) < 1e-9 * s["min"] and abs(s["max"] - max(factor)) < 1e-9 * s["max"]
for k in ("pass", "counterweight", "lab.lower", "lab.upper", "lab.normal"):
    assert summ[k]["n"] == n, k
up = [c["lab"]["upper"] for c in cases]
assert abs(summ["lab.upper"]["q95"] - quantile(up, 0.95)) <= 1e-8 * quantile(up, 0.95)
csv = open(tmp + "/summary.csv").read().splitlines()
assert csv[0] == "key,unit,n,mean,sd,min,q05,q50,q95,max", csv[0]
# the summary's units: the key's as drawn ("m"), bare numbers "SI", the outputs' own
units = {s["key"]: s["unit"] for s in summ.values()}
assert units["lab.bent_pipe_length"] == "m" and units["field.friction"] == "SI", units
assert units["counterweight"] == "kg" and units["lab.upper"] == "N" and units["pass"] == "pairs"
assert all(l.split(",")[1] == units[l.split(",")[0]] for l in csv[1:])
assert len(csv) == 1 + len(summ)
print("monte carlo: means, SDs and quantiles within their closed-form tolerances")
PY
