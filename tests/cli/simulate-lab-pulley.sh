# The lab chain's counterweight over a movable pulley (issue 11/12): the
# simulated chain's lower block has the inertia the rigging reflects, MA^2 m,
# and still pulls the rigged force.  sim/c47-lab-pulley.yaml runs the C-47 lab
# chain frictionless and undamped from rest into a constant acceleration a of
# the travelling block; the script below solves that linear chain in closed
# form from the sizing's blocks, springs and lower force alone (not from the
# simulated chain), by modes, and compares every sample of the ramp.
#
# With x the blocks' upward travel, c_k = cos(dth_k / 2), M = diag(m_k / c_k)
# and K the springs' tridiagonal stiffness (block 0, the counterweight, on the
# lower wire, the top block on the upper wire to the travelling block z(t)):
#   M x'' = -K x + K_top z e_top,  z = a t^2 / 2 from rest;
# x = z 1 + s + x_h with K s = -a M 1 and x_h(0) = -s, x_h'(0) = 0, so
#   HKL - F0 = K_top (z - x_top) = a sum(m_k / c_k) - K_top x_h,top(t),
# x_h a sum of the modes' cos(w_j t) (Jacobi eigen-decomposition below).
# The counterweight is the rig's to order (bendrig check's bill, 59.40 kg; Appendix
# D's m = F_lower eta / (MA g_cw) = 1430.40 x 0.95 / (2 x 9.8) = 69.33 kg stays
# size's): the chain feels MA^2 m and is pulled by MA m g / eta times the
# transition pipe's capstan e^(mu |90 deg - end inclination|), mu = 0.25 the
# design's friction.  The springs' and wires' contact: each block takes the
# bend from the middle of the spring below to the middle of the one above (the
# pipe's ends for the end blocks), its inclination the profile's mean there.
# With m itself as the block's inertia the HKL would miss by over 1 N: the
# script checks that too.
set -eu
P="2-3/8 DP 4.85,3-1/2 DP 9.50"
"$BENDRIG" size sim/c47-lab-pulley.yaml --format json >"$TMP/size.json"
"$BENDRIG" simulate sim/c47-lab-pulley.yaml --pair "$P" >"$TMP/hkl.csv"
"$BENDRIG" check sim/c47-lab-pulley.yaml --pair "$P" --format json >"$TMP/check.json" || true
python3 - "$TMP" <<'PY'
import json, math, sys
tmp = sys.argv[1]
d = json.load(open(tmp + "/size.json"))
cand = [c for c in d["candidates"] if c["pipe"] == "2-3/8 DP 4.85"][0]
ch = [c for c in cand["lab"]["chains"] if c["pipe"] == "3-1/2 DP 9.50"][0]
cw = d["counterweight"]
assert cw["mechanical_advantage"] == 2 and cw["sheaves"] == 1 and cw["sheave_efficiency"] == 0.95
g, gcw, a, t0, t1 = 9.81, 9.8, 0.01, 1.0, 21.0
F = cand["lab"]["lower"]
ma, eta = 2.0, 0.95
m_d = F * eta / (ma * gcw)                     # Appendix D's hanging mass
assert abs(m_d - cand["lab"]["counterweight"]) < 1e-9 * m_d
bill = {b["part"]: b for b in json.load(open(tmp + "/check.json"))["bill"]}
m = bill["counterweight to order"]["quantity"]  # the rig's, to order
md, inc = d["profile"]["md"], d["profile"]["inclination"]
def inc_at(x):                                 # linear in lab MD, clamped
    if x <= md[0]:
        return inc[0]
    for i in range(1, len(md)):
        if x <= md[i]:
            return inc[i - 1] + (inc[i] - inc[i - 1]) * (x - md[i - 1]) / (md[i] - md[i - 1])
    return inc[-1]
def inc_mean(a, b):                            # exact for the piecewise-linear profile
    xs = [a] + [x for x in md if a < x < b] + [b]
    return sum((xs[i + 1] - xs[i]) * (inc_at(xs[i]) + inc_at(xs[i + 1])) / 2
               for i in range(len(xs) - 1)) / (b - a)
capstan = math.exp(0.25 * abs(math.pi / 2 - inc[-1]))
pull = ma * m * g / eta * capstan              # its static pull at the lab's g
blocks = ch["block_list"]                      # deepest first
for i, b in enumerate(blocks):                 # the contact: spring middles to spring middles
    lo = d["lab_length"] if i == 0 else 0.5 * (b["bottom"] + blocks[i - 1]["top"])
    hi = 0.0 if i + 1 == len(blocks) else 0.5 * (b["top"] + blocks[i + 1]["bottom"])
    b["inclination"], b["inclination_change"] = inc_mean(hi, lo), inc_at(lo) - inc_at(hi)
K = [ch["wireline"]["lower"]["stiffness"]] + [ch["spring_stiffness"]] * (len(blocks) - 1) \
    + [ch["wireline"]["upper"]["stiffness"]]   # K[k]: the spring above chain block k

def closed_form(inertia):
    mass = [inertia] + [b["mass"] for b in blocks]
    cos = [1.0] + [math.cos(b["inclination_change"] / 2) for b in blocks]
    incl = [0.0] + [b["inclination"] for b in blocks]
    n = len(mass)
    F0 = pull + sum(mass[k] * g * math.cos(incl[k]) / cos[k] for k in range(1, n))
    Mp = [mass[k] / cos[k] for k in range(n)]
    Kt = [[0.0] * n for _ in range(n)]
    for k in range(n):                         # spring k joins block k to k + 1 (or z)
        Kt[k][k] += K[k]
        if k > 0:
            Kt[k][k] += K[k - 1]
            Kt[k][k - 1] = Kt[k - 1][k] = -K[k - 1]
    # s = -a K^-1 M 1 (Gauss elimination)
    A = [row[:] + [-a * Mp[i]] for i, row in enumerate(Kt)]
    for i in range(n):
        for j in range(i + 1, n):
            f = A[j][i] / A[i][i]
            A[j] = [x - f * y for x, y in zip(A[j], A[i])]
    s = [0.0] * n
    for i in reversed(range(n)):
        s[i] = (A[i][n] - sum(A[i][j] * s[j] for j in range(i + 1, n))) / A[i][i]
    # modes of M^-1/2 K M^-1/2 by cyclic Jacobi rotations
    S = [[Kt[i][j] / math.sqrt(Mp[i] * Mp[j]) for j in range(n)] for i in range(n)]
    V = [[float(i == j) for j in range(n)] for i in range(n)]
    for sweep in range(100):
        off = sum(S[i][j] ** 2 for i in range(n) for j in range(n) if i != j)
        if off < 1e-30:
            break
        for p in range(n):
            for q in range(p + 1, n):
                if abs(S[p][q]) < 1e-300:
                    continue
                th = 0.5 * math.atan2(2 * S[p][q], S[q][q] - S[p][p])
                c, sn = math.cos(th), math.sin(th)
                for k in range(n):
                    skp, skq = S[k][p], S[k][q]
                    S[k][p], S[k][q] = c * skp - sn * skq, sn * skp + c * skq
                for k in range(n):
                    spk, sqk = S[p][k], S[q][k]
                    S[p][k], S[q][k] = c * spk - sn * sqk, sn * spk + c * sqk
                for k in range(n):
                    vkp, vkq = V[k][p], V[k][q]
                    V[k][p], V[k][q] = c * vkp - sn * vkq, sn * vkp + c * vkq
    w = [math.sqrt(S[j][j]) for j in range(n)]
    y0 = [-math.sqrt(Mp[i]) * s[i] for i in range(n)]          # x_h(0) = -s, mass-weighted
    amp = [sum(V[i][j] * y0[i] for i in range(n)) for j in range(n)]
    top = n - 1
    rise = a * sum(Mp)
    def hkl(t):
        if t <= t0:
            return F0
        tau = t - t0
        xh = sum(V[top][j] * amp[j] * math.cos(w[j] * tau) for j in range(n)) / math.sqrt(Mp[top])
        return F0 + rise - K[top] * xh
    return F0, hkl, w

rows = [l.split(",") for l in open(tmp + "/hkl.csv").read().split("\n")[1:] if l]
sim = [(float(r[0]), float(r[2])) for r in rows]
F0, hkl, w = closed_form(ma * ma * m)
assert abs(sim[0][1] - F0) < 1e-9 * F0, (sim[0][1], F0)
err = max(abs(h - hkl(t)) for t, h in sim if t <= t1)
print("static %.6f N, closed form %.6f N; lowest mode %.4f s; max |HKL - closed form| %.2e N"
      % (sim[0][1], F0, 2 * math.pi / min(w), err))
assert err < 1e-3, err
_, hkl_m, _ = closed_form(m)           # the counterweight's own mass as its inertia
miss = max(abs(h - hkl_m(t)) for t, h in sim if t <= t1)
print("with m = %.2f kg as the inertia instead: max miss %.2f N" % (m, miss))
assert miss > 1.0, miss
PY
# verify hangs the counterweight to order (the rig model's, 59.4 kg, not Appendix D's 69.3 kg)
# over the transition pipe's capstan 1.135, which multiplies the inertia too:
# 1.135386 x 2^2 x 59.4 = 269.8 kg
"$BENDRIG" verify sim/c47-lab-pulley.yaml --pair "$P" --scaling thesis >"$TMP/v.txt"
grep -F "counterweight: 59.4 kg hanging (to order) over a rigging of MA 2 and the transition pipe's capstan 1.135" "$TMP/v.txt"
grep -F "inertia at the chain's lower end: 269.8 kg" "$TMP/v.txt"
