# bendrig sweep (issue 16) against the single commands: every case of a
# two-key grid (friction x lab length) gives the pass count, recommended
# pair, factor, counterweight and lab forces that `check` and `size` print
# for the design with the same --set overrides, in case order, the first
# --vary slowest; -j 1, -j 2 and -j 5 print the same bytes.
set -eu
D=../../designs/c47-buildup.yaml
"$BENDRIG" sweep $D --vary field.friction=0.2:0.3:0.05 --vary 'lab.bent_pipe_length=8:12:2 m' \
    -j 2 >"$TMP/j2.jsonl"
"$BENDRIG" sweep $D --vary field.friction=0.2:0.3:0.05 --vary 'lab.bent_pipe_length=8:12:2 m' \
    -j 1 >"$TMP/j1.jsonl"
"$BENDRIG" sweep $D --vary field.friction=0.2:0.3:0.05 --vary 'lab.bent_pipe_length=8:12:2 m' \
    --jobs 5 >"$TMP/j5.jsonl"
cmp "$TMP/j1.jsonl" "$TMP/j2.jsonl"
cmp "$TMP/j1.jsonl" "$TMP/j5.jsonl"
i=0
for mu in 0.2 0.25 0.3; do
    for len in 8 10 12; do
        i=$((i + 1))
        "$BENDRIG" check $D --set field.friction=$mu --set "lab.bent_pipe_length=$len m" \
            --format json >"$TMP/check$i.json" || true
        "$BENDRIG" size $D --set field.friction=$mu --set "lab.bent_pipe_length=$len m" \
            --format json >"$TMP/size$i.json"
    done
done
python3 - "$TMP" <<'PY'
import json, sys
tmp = sys.argv[1]
lines = [json.loads(l) for l in open(tmp + "/j1.jsonl")]
assert len(lines) == 9, len(lines)
i = 0
for mu in (0.2, 0.25, 0.3):
    for length in (8, 10, 12):
        c = lines[i]
        i += 1
        assert c["case"] == i
        assert c["set"] == {"field.friction": mu, "lab.bent_pipe_length": "%d m" % length}, c["set"]
        ck = json.load(open("%s/check%d.json" % (tmp, i)))
        sz = json.load(open("%s/size%d.json" % (tmp, i)))
        assert c["pass"] == ck["pass"], (i, c["pass"], ck["pass"])
        assert c["pairs"] == len(ck["pairs"])
        assert c["recommended"] == (ck["best"] is not None)
        if ck["best"] is not None:
            assert (c["pipe"], c["chain"]) == (ck["best"]["pipe"], ck["best"]["chain"]), i
        assert abs(c["factor"] - sz["factor"]) <= 1e-9 * sz["factor"]
        cand = [x for x in sz["candidates"] if x["pipe"] == c["pipe"]][0]["lab"]
        for k in ("lower", "upper", "normal"):
            assert abs(c["lab"][k] - cand[k]) <= 1e-9 * abs(cand[k]), (i, k)
        assert abs(c["counterweight"] - cand["counterweight"]) <= 1e-9 * cand["counterweight"]
        pair = [p for p in ck["pairs"] if p["pipe"] == c["pipe"] and p["chain"] == c["chain"]][0]
        # the dynamic check is the verification's, which sweep runs only with --verify
        assert c["checks"] == {x["id"]: x["status"] for x in pair["checks"]
                               if x["id"] != "dynamic"}, i
        assert [x["status"] for x in pair["checks"] if x["id"] == "dynamic"] == ["WARN"], i
print("9 cases match check and size")
PY
