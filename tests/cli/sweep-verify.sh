# bendrig sweep --verify (issue 16): each case's fidelity per law equals
# what `bendrig verify` prints for the design with the same --set, and
# --summary adds the fidelity rows only when verifying.
set -eu
D=../../designs/c47-buildup.yaml
"$BENDRIG" sweep $D --vary field.friction=0.2,0.3 --verify -j 2 >"$TMP/s.jsonl"
for mu in 0.2 0.3; do
    "$BENDRIG" verify $D --set field.friction=$mu --format json >"$TMP/v$mu.jsonl"
done
"$BENDRIG" sweep $D --vary field.friction=0.2,0.3 --verify --summary >"$TMP/sum.jsonl"
"$BENDRIG" sweep $D --vary field.friction=0.2,0.3 --summary >"$TMP/sum0.jsonl"
python3 - "$TMP" <<'PY'
import json, sys
tmp = sys.argv[1]
cases = [json.loads(l) for l in open(tmp + "/s.jsonl")]
assert len(cases) == 2
for c, mu in zip(cases, ("0.2", "0.3")):
    for v in map(json.loads, open("%s/v%s.jsonl" % (tmp, mu))):
        f = c["fidelity"][v["scaling"]]
        for k in ("static", "peak", "rms"):
            assert abs(f[k] - v["error"][k]) <= 1e-9 * abs(v["error"][k]), (mu, k)
        assert abs(f["rise_ratio"] - v["rise_ratio"]) <= 1e-9 * v["rise_ratio"]
keys = [json.loads(l)["key"] for l in open(tmp + "/sum.jsonl")]
assert "fidelity.froude.rms" in keys and "fidelity.thesis.static" in keys, keys
keys0 = [json.loads(l)["key"] for l in open(tmp + "/sum0.jsonl")]
assert not any(k.startswith("fidelity") for k in keys0), keys0
PY
