#!/usr/bin/env python3
"""Static HKL of the two chains `bendrig verify` runs on the shipped C-47
design, independent of bendrig's chain, chainbuild and verify code (the
expected values of tests/unit/test-verify.c).

    ./bendrig size designs/c47-buildup.yaml --format json > thesis.json
    ./bendrig size designs/c47-buildup.yaml --format json \
        --set lab.scaling=froude > froude.json
    ./bendrig check designs/c47-buildup.yaml --format json > thesis-check.json
    ./bendrig check designs/c47-buildup.yaml --format json \
        --set lab.scaling=froude > froude-check.json
    python3 tests/unit/c47-verify-static.py thesis.json froude.json \
        thesis-check.json froude-check.json

Field: the 668.0 m section of the 2-3/8 DP 4.85 candidate in 73 equal
joints (668.0 / 9.1 rounded), each joint's mean inclination by a fine
midpoint rule over the sized profile (lab MD x f) and its inclination change
between its ends, under the string below as a frictionless block whose
buoyed weight component is the sized lower force; thesis eqs. (59)/(63)
bottom up (the larger branch), Bf 0.88506, g 9.81, mu 0.25.  With mu 0 the
top force is F_lower + sum Bf m g cos(th) / cos(dth / 2), which a fine
integral of Bf w g cos(inc) over the section (Bf w g dTVD) matches to
O(joint^2).

Lab: the recommended pair (2-7/8 DP 6.85 chain, 5 blocks) at the block
positions the sizing lays out (block_list, deepest first), each block
taking the bend from the middle of the spring below it to the middle of
the spring above (the end blocks to the pipe's ends), counterweight
lower / 9.8 kg hanging under g 9.81, dry, mu 0.25 on the blocks: the
Appendix D counterweight; then the counterweight to order (the check's
counterweight item, 128.4 kg) over the transition pipe's capstan
e^(mu |90 deg - end inclination|), which multiplies the wire's whole
tension, and under froude an inertia trolley of (string below's mass / f -
capstan m_cw) / capstan kg whose rolling friction 0.002 m g adds to the
wire's tension before the capstan."""
import json, math, sys

G, BF, MU = 9.81, 0.88506, 0.25


def load(path):
    d = json.load(open(path))
    md, inc = d['profile']['md'], d['profile']['inclination']

    def inc_at(x):
        if x <= md[0]:
            return inc[0]
        for i in range(1, len(md)):
            if x <= md[i]:
                t = (x - md[i - 1]) / (md[i] - md[i - 1])
                return inc[i - 1] + t * (inc[i] - inc[i - 1])
        return inc[-1]

    def mean(a, b, n=4000):
        h = (b - a) / n
        return sum(inc_at(a + (i + .5) * h) for i in range(n)) / n

    return d, inc_at, mean


def static(blocks, g, bf, F=0.0):  # deepest first: (m, th, dth, mu)
    for (m, th, dth, mu) in blocks:
        W = bf * m * g
        s, c = math.sin(dth / 2), math.cos(dth / 2)
        low = (W * (math.cos(th) + mu * math.sin(th)) - F * (mu * s - c)) / (mu * s + c)
        high = (W * (math.cos(th) - mu * math.sin(th)) + F * (mu * s + c)) / (-mu * s + c)
        F = max(low, high)
    return F


d, inc_at, mean = load(sys.argv[1])
f = d['factor']
cand = d['candidates'][0]
w = 4.85 * 1.488164
lower = cand['field']['lower']
nj = round(668.0 / 9.1)
ln = 668.0 / nj
joints = []
for k in range(nj):  # deepest first, lab MD
    bot, top = (668.0 - k * ln) / f, (668.0 - (k + 1) * ln) / f
    joints.append((w * ln, mean(top, bot), inc_at(bot) - inc_at(top)))
print("field: %d joints, static HKL %.2f N (mu %.2f), lower %.2f N"
      % (nj, static([(m, th, dth, MU) for m, th, dth in joints], G, BF, lower), MU, lower))
fric0 = static([(m, th, dth, 0.0) for m, th, dth in joints], G, BF, lower)
n = 20000
tvd = sum(math.cos(inc_at((i + .5) * 10.0 / n)) for i in range(n)) * 668.0 / n
print("field frictionless: chain %.2f N, F_lower + Bf w g dTVD %.2f N"
      % (fric0, lower + BF * w * G * tvd))

for path in sys.argv[1:3]:
    d, inc_at, mean = load(path)
    c = d['candidates'][0]
    ch = c['lab']['chains'][1]
    bl = ch['block_list']
    L = d['lab_length']
    blocks = []
    for i, b in enumerate(bl):  # deepest first
        lo = L if i == 0 else 0.5 * (b['bottom'] + bl[i - 1]['top'])
        hi = 0.0 if i + 1 == len(bl) else 0.5 * (b['top'] + bl[i + 1]['bottom'])
        blocks.append((b['mass'], mean(hi, lo), inc_at(lo) - inc_at(hi), MU))
    cw = (c['lab']['lower'] / 9.8, 0.0, 0.0, 0.0)
    print("lab (%s): %d blocks with the springs' bend, static HKL %.2f N"
          % (path, len(bl), static([cw] + blocks, G, 1.0)))

ROLL, BELOW = 0.002, 1829.5 + 1099.6
for path, check, froude in ((sys.argv[1], sys.argv[3], 0), (sys.argv[2], sys.argv[4], 1)):
    d, inc_at, mean = load(path)
    ck = json.load(open(check))
    c = d['candidates'][0]
    pair = [p for p in ck['pairs'] if p['pipe'] == '2-3/8 DP 4.85' and p['chain'] == '2-7/8 DP 6.85'][0]
    m_cw = [i for i in pair['checks'] if i['id'] == 'counterweight'][0]['value']
    cap = math.exp(MU * abs(math.pi / 2 - d['profile']['inclination'][-1]))
    target = w * BELOW / d['factor']
    m_t = (target - cap * m_cw) / cap if froude else 0.0
    pull = cap * (m_cw * G + ROLL * m_t * G)
    ch = c['lab']['chains'][1]
    bl = ch['block_list']
    L = d['lab_length']
    blocks = []
    for i, b in enumerate(bl):
        lo = L if i == 0 else 0.5 * (b['bottom'] + bl[i - 1]['top'])
        hi = 0.0 if i + 1 == len(bl) else 0.5 * (b['top'] + bl[i + 1]['bottom'])
        blocks.append((b['mass'], mean(hi, lo), inc_at(lo) - inc_at(hi), MU))
    print("lab as ordered (%s): counterweight %.4f kg, capstan %.6f, trolley %.4f kg, "
          "inertia %.4f kg (target %.4f), static HKL %.2f N"
          % (path, m_cw, cap, m_t, cap * (m_cw + m_t), target,
             static([(pull / G, 0.0, 0.0, 0.0)] + blocks, G, 1.0)))