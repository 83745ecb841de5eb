# lab.chain_weight (the review's F4, open item 3 of session 3): in 10 ppg mud
# (Bf = 1 - 10 ppg / 7850 kg/m^3 = 0.847355) the Appendix D chain, sized to the
# field pipe's DRY weight / f, is Bf^-1 = 1.18 x too heavy for the buoyed field
# forces it stands for.  ISCWSA No. 2 (tests/data/review) at 10 ppg, pair
# 4 DP 14.00 / 4 DP 15.70:
#   - chain mass: dry 208.3430 kg (Appendix D, lab.weight), buoyed 176.5404 kg
#     = Bf x 208.3430 (the block_list's masses, summed here);
#   - the rig model's reading (check, `reading`), against an independent
#     python rig model (thesis eqs. 59/63 per block, Euler-Eytelwein capstans
#     for wires and springs, block inclinations integrated here from the
#     profile) on size's block_list: dry 14302 N = +2.4 % of the 13960 N
#     target (python 14301.7 N, +2.45 %), buoyed 13940 N = -0.1 % (python
#     13939.7 N, -0.15 %); the dry WARN names the key: "lab.chain_weight:
#     buoyed would read -0.1 %";
#   - verify's static HKL error: dry +2.473 % (thesis), +2.539 % (froude);
#     buoyed -0.087 % (thesis), -0.022 % (froude): within 0.2 % points of the
#     python static reading (verify's field run is the jointed field string,
#     not the soft-string target; the froude springs are stiffer);
#   - the similarity row "upper tension / section weight in its fluid":
#     0.847 distorted ("the lab chain is dry") dry, kept (ratio 1 +- 0.01)
#     buoyed.
# F5: verify on this pair (it FAILs inside) says so in its text; its JSON
# keeps exactly its keys.
set -u
fail() { echo "FAIL: $*"; exit 1; }
D=review/iscwsa2-buildup.yaml
PAIR="4 DP 14.00,4 DP 15.70"
BF=0.847355
for w in dry buoyed; do
    "$BENDRIG" size "$D" --set field.mud_density=10ppg --set lab.chain_weight=$w --format json \
        >"$TMP/size-$w.json" 2>"$TMP/err" || fail "size $w: $(cat "$TMP/err")"
    "$BENDRIG" check "$D" --set field.mud_density=10ppg --set lab.chain_weight=$w --format json \
        >"$TMP/check-$w.json" 2>"$TMP/err"
    [ $? -le 1 ] || fail "check $w: $(cat "$TMP/err")"
    "$BENDRIG" verify "$D" --set field.mud_density=10ppg --set lab.chain_weight=$w --pair "$PAIR" \
        >"$TMP/verify-$w.txt" 2>"$TMP/err" || fail "verify $w: $(cat "$TMP/err")"
    "$BENDRIG" verify "$D" --set field.mud_density=10ppg --set lab.chain_weight=$w --pair "$PAIR" \
        --format json >"$TMP/verify-$w.json" 2>"$TMP/err" || fail "verify json $w: $(cat "$TMP/err")"
done
python3 - "$TMP" "$BF" <<'PY' || exit 1
import json, math, sys
tmp, bf = sys.argv[1], float(sys.argv[2])
cand, chain, mu, g = "4 DP 14.00", "4 DP 15.70", 0.25, 9.81
def die(m):
    print("FAIL:", m); sys.exit(1)

def rig_read(d):
    """the rig model, written again from the thesis's equations"""
    md, inc = d['profile']['md'], d['profile']['inclination']
    def inc_at(x):
        if x <= md[0]: return inc[0]
        for i in range(1, len(md)):
            if x <= md[i]:
                t = (x - md[i-1]) / (md[i] - md[i-1]); return inc[i-1] + t * (inc[i] - inc[i-1])
        return inc[-1]
    def mean_inc(a, b, n=4000):
        h = (b - a) / n
        return sum(inc_at(a + (k + 0.5) * h) for k in range(n)) / n
    c = next(x for x in d['candidates'] if x['pipe'] == cand)
    ch = next(x for x in c['lab']['chains'] if x['pipe'] == chain)
    cap = lambda a, b, T: T * math.exp(mu * abs(inc_at(b) - inc_at(a)))
    T, blocks = c['lab']['lower'], ch['block_list']  # counterweight sized to the target lower
    for k, b in enumerate(blocks):
        W, th = b['mass'] * g, mean_inc(b['top'], b['bottom'])
        dth = inc_at(b['bottom']) - inc_at(b['top'])
        s, co = math.sin(dth / 2), math.cos(dth / 2)
        low = (W * (math.cos(th) + mu * math.sin(th)) - T * (mu * s - co)) / (mu * s + co)
        high = (W * (math.cos(th) - mu * math.sin(th)) + T * (mu * s + co)) / (-mu * s + co)
        T = max(low, high)
        if k + 1 < len(blocks):
            T = cap(blocks[k + 1]['bottom'], b['top'], T)
    T = cap(0, blocks[-1]['top'], T)
    return T, c['lab']['upper'], sum(b['mass'] for b in blocks), c['lab']['weight']

want = {"dry": (+2.4, "+2.473", "+2.539"), "buoyed": (-0.1, "-0.087", "-0.022")}
for w in ("dry", "buoyed"):
    size = json.load(open("%s/size-%s.json" % (tmp, w)))
    T, target, m, m_dry = rig_read(size)
    if abs(m_dry - 208.3430) > 5e-4: die("%s: Appendix D lab weight %.4f, not 208.3430" % (w, m_dry))
    if abs(m / m_dry - (bf if w == "buoyed" else 1)) > 1e-5: die("%s: chain %.4f kg / %.4f" % (w, m, m_dry))
    ck = json.load(open("%s/check-%s.json" % (tmp, w)))
    p = next(x for x in ck['pairs'] if x['pipe'] == cand and x['chain'] == chain)
    rd = next(x for x in p['checks'] if x['id'] == 'reading')
    if abs(rd['value'] - T) > 1: die("%s: check reads %.1f N, python %.1f N" % (w, rd['value'], T))
    if abs(rd['limit'] - target) > 1e-6: die("%s: target %.3f, size's lab upper %.3f" % (w, rd['limit'], target))
    gap = 100 * (T / target - 1)
    if abs(gap - want[w][0]) > 0.06: die("%s: python gap %+.2f %%, want %+.1f" % (w, gap, want[w][0]))
    hint = "lab.chain_weight: buoyed would read -0.1 %"
    if (w == "dry") != (hint in rd['detail']) or (w == "dry") != (rd['status'] == "WARN"):
        die("%s: reading %s '%s'" % (w, rd['status'], rd['detail']))
    sim = next(x for x in p['similarity'] if x['quantity'] == "upper tension / section weight in its fluid")
    if w == "dry" and (sim['kept'] or abs(sim['ratio'] - 0.847) > 1e-3): die("dry similarity %s" % sim)
    if w == "buoyed" and (not sim['kept'] or abs(sim['ratio'] - 1) > 0.01): die("buoyed similarity %s" % sim)
    # thesis law: K / f and m / f keep sqrt(K/m) dry; the buoyed chain's Bf m / f makes it
    # 1 / sqrt(Bf) = 1.0863, and says why; inertial / static stays Bf / f (the factor's)
    sims = {x['quantity']: x for x in p['similarity']}
    nf, ia = sims["natural frequency sqrt(K/m)"], sims["inertial / static force m a / T_upper"]
    want_nf = 1 if w == "dry" else 1 / math.sqrt(bf)
    if abs(nf['ratio'] - want_nf) > 2e-3 or ("buoyed chain" in nf['why']) != (w == "buoyed"):
        die("%s natural frequency %s, want ratio %.4f" % (w, nf, want_nf))
    if "by the factor" not in ia['why']: die("%s inertial / static %s" % (w, ia))
    laws = [json.loads(l) for l in open("%s/verify-%s.json" % (tmp, w))]
    keys = ["scaling", "factor", "time_factor", "field", "lab", "lab_scaled", "error", "rise_ratio",
            "damping_field", "damping_lab", "inertia", "inertia_mass", "counterweight", "provenance"]
    for v, s in zip(laws, want[w][1:]):
        if list(v.keys()) != keys: die("%s: verify JSON keys %s" % (w, list(v.keys())))
        e = 100 * v['error']['static']
        if "%+.3f" % e != s: die("%s %s: verify static %+.3f %%, want %s" % (w, v['scaling'], e, s))
        if abs(e - gap) > 0.2: die("%s %s: verify static %+.3f %% vs rig model %+.2f %%" % (w, v['scaling'], e, gap))
PY
for w in dry buoyed; do
    grep -qx "this pair FAILs inside: not buildable; the fidelity below is of a rig that cannot be built" \
        "$TMP/verify-$w.txt" || fail "verify $w does not name the failed check: $(head -3 "$TMP/verify-$w.txt")"
done
# a pair that passes says nothing of the kind
"$BENDRIG" verify "$D" --set field.mud_density=10ppg --set lab.chain_weight=buoyed \
    --pair "3-1/2 DP 13.30,3-1/2 DP 15.50" --scaling thesis >"$TMP/pass.txt" 2>"$TMP/err" ||
    fail "verify passing pair: $(cat "$TMP/err")"
grep -q "FAILs" "$TMP/pass.txt" && fail "a passing pair is called not buildable"
exit 0
