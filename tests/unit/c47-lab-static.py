#!/usr/bin/env python3
"""Static HKL of the C-47 lab chain, independent of bendrig's chain and
chainbuild code (the expected values of tests/unit/test-rig.c).

    ./bendrig size designs/c47-buildup.yaml --format json > size.json
    python3 tests/unit/c47-lab-static.py size.json

From the sized lab profile (md, inclination) and the lab forces only, it
lays out the best pair's chain (2-3/8 DP 4.85 field pipe, 3-1/2 DP 9.50
chain pipe, 4 blocks) by the sizing rules (a) weight, (b) centred slack,
springs 0.48 m stretched by the mean lab tension over (n - 1) K_lab, takes
each block's mean inclination by a fine midpoint rule and its inclination
change between its ends, then solves thesis eqs. (59)/(63) bottom up (the
larger branch) with the counterweight as a vertical frictionless block
under gravity 9.81, dry chain (Bf 1), mu 0.25 on the blocks."""
import json, math, sys

d = json.load(open(sys.argv[1]))
md, inc = d['profile']['md'], d['profile']['inclination']


def inc_at(x):
    if x <= md[0]:
        return inc[0]
    for i in range(1, len(md)):
        if x <= md[i]:
            t = (x - md[i - 1]) / (md[i] - md[i - 1])
            return inc[i - 1] + t * (inc[i] - inc[i - 1])
    return inc[-1]


def mean(a, b, n=20000):
    h = (b - a) / n
    return sum(inc_at(a + (i + .5) * h) for i in range(n)) / n


f = 668.0 / 10.0
L, trip = 10.0, 30.0 / f
wf, wc = 4.85 * 1.488164, 9.50 * 1.488164   # kg/m, ppf x 1.488164
ltot = wf * 668.0 / f / wc                   # rule (a): blocks weigh the lab weight
nb = 4
lb = ltot / nb
mb = wc * lb
lab = d['candidates'][0]['lab']
lower, upper, k_lab = lab['lower'], lab['upper'], lab['stiffness']
stretch = (lower + upper) / 2 / ((nb - 1) * k_lab)
chain = ltot + (nb - 1) * (0.48 + stretch)
top = trip + (L - chain - trip) / 2           # rule (b): slack shared by both ends
g, mu = 9.81, 0.25


def static(blocks):  # deepest first
    F = 0.0
    for (m, th, dth, mu_k) in blocks:
        W = m * g
        s, c = math.sin(dth / 2), math.cos(dth / 2)
        low = (W * (math.cos(th) + mu_k * math.sin(th)) - F * (mu_k * s - c)) / (mu_k * s + c)
        high = (W * (math.cos(th) - mu_k * math.sin(th)) + F * (mu_k * s + c)) / (-mu_k * s + c)
        F = max(low, high)
    return F


blk = []  # top down
for i in range(nb):
    a = top + i * (lb + 0.48 + stretch)
    b = a + lb
    blk.append((mb, mean(a, b), inc_at(b) - inc_at(a), mu))
for name, m_cw in (("counterweight F/9.8 kg (Appendix D mass)", lower / 9.8),
                   ("counterweight pulling F (mass F/9.81)", lower / 9.81)):
    cw = (m_cw, 0.0, 0.0, 0.0)
    print("%s: right order %.2f N, reversed %.2f N"
          % (name, static([cw] + blk[::-1]), static([cw] + blk)))

# The rig model (src/rig.c) with wires and springs in contact (mu 0.25): each
# weightless wire or spring gains e^(mu |dtheta|) over its bend (Euler-Eytelwein),
# the lower wire also over the transition pipe (90 deg - the lab end inclination),
# and the counterweight is sized so that the tension at the deepest block is F.
pos = [(top + i * (lb + 0.48 + stretch), top + i * (lb + 0.48 + stretch) + lb) for i in range(nb)]
cap = lambda a, b: math.exp(mu * abs(inc_at(b) - inc_at(a)))
beta = math.pi / 2 - inc[-1]
gain = math.exp(mu * beta) * cap(pos[-1][1], L)
T = lower                      # at the deepest block's lower end
for i in range(nb - 1, -1, -1):  # bottom up
    m, th, dth, mu_k = blk[i]
    W = m * g
    s, c = math.sin(dth / 2), math.cos(dth / 2)
    low = (W * (math.cos(th) + mu_k * math.sin(th)) - T * (mu_k * s - c)) / (mu_k * s + c)
    high = (W * (math.cos(th) - mu_k * math.sin(th)) + T * (mu_k * s + c)) / (-mu_k * s + c)
    T = max(low, high)
    if i > 0:
        T *= cap(pos[i - 1][1], pos[i][0])   # the spring up to the next block
T *= cap(0, pos[0][0])                      # upper wire to the top of the bent pipe
print("rig model, mu 0.25 on wires and springs: transition capstan %.4f, counterweight "
      "%.2f kg, reading %.2f N (target %.2f N, %+.2f %%)"
      % (math.exp(mu * beta), lower / gain / 9.8, T, upper, 100 * (T / upper - 1)))
