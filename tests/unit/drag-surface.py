#!/usr/bin/env python3
"""Independent check of the surface hookload of designs/c47-buildup.yaml
(issue 16), no numpy: the 2-3/8 DP 4.85 string (4.85 ppf = 7.2176 kg/m,
Bf 0.88506, g 9.81, so w = Bf m g) from the surface to the bit, mu 0.25
everywhere, Cs 1, bit off bottom, no travelling block.

The well, top down:
  - above the first survey station (MD 740.5 m, inc 12.9 deg, TVD 738.7 m
    from the file's tie-in): vertical to a kick-off point, then a constant
    build to 12.9 deg; the build's length L satisfies MD0 - TVD0 =
    L (1 - sin(inc0)/inc0) (the TVD of a 2D arc from vertical is
    L sin(inc)/inc);
  - the 25 survey stations (designs/c47-buildup-survey.csv), minimum-
    curvature arcs between them: the tangent on the great circle (slerp);
  - below: a kink to 63.3 deg, 1829.5 m straight, a kink to 91.5 deg, 1099.6
    m straight, at the azimuth of the last station.
Soft string (Johancsik 1984 vector form): dT/ds = w t_z + sg mu |w (z - t_z t)
+ T dt/dMD|, s up, RK4 at STEP m; a kink is a capstan, T_top = T_bot
exp(sg mu beta) in tension.  Prints the surface tension pulling out
(sg = +1), running in (sg = -1) and static (sg = 0) with its closed form
w * TVD_bit (TVD by minimum curvature, ratio factor 2/beta tan(beta/2))."""
import csv
import os
from math import sin, cos, acos, sqrt, tan, radians, exp

HERE = os.path.dirname(os.path.abspath(__file__))
SURVEY = os.path.join(HERE, "..", "..", "designs", "c47-buildup-survey.csv")
W = 0.88506 * 4.85 * 1.48816394 * 9.81
MU, STEP = 0.25, 0.05
BELOW = [(1829.5, 63.3), (1099.6, 91.5)]


def tdir(i, a):
    return [sin(i) * cos(a), sin(i) * sin(a), cos(i)]


def dogleg(i1, a1, i2, a2):
    c = cos(i2 - i1) - sin(i1) * sin(i2) * (1 - cos(a2 - a1))
    return acos(max(-1.0, min(1.0, c)))


def stations():
    rows = [r for r in open(SURVEY) if not r.startswith("#")]
    st = [(float(r["md_m"]), radians(float(r["inc_deg"])), radians(float(r["azi_deg"])))
          for r in csv.DictReader(rows)]
    md0, i0, a0 = st[0]
    tvd0 = 738.7
    arc = (md0 - tvd0) / (1 - sin(i0) / i0)
    top = [(0.0, 0.0, a0), (md0 - arc, 0.0, a0)]
    md, _, az = st[-1]
    low = []
    for length, inc in BELOW:
        low += [(md, radians(inc), az), (md + length, radians(inc), az)]
        md += length
    return top + st + low, tvd0


def tvd_bit(path, tvd0=None):
    tvd = 0.0
    for (m1, i1, a1), (m2, i2, a2) in zip(path, path[1:]):
        b = dogleg(i1, a1, i2, a2)
        rf = 2 / b * tan(b / 2) if b > 1e-12 else 1.0
        tvd += (m2 - m1) / 2 * (cos(i1) + cos(i2)) * rf
    return tvd


def interval(T, top, bot, L, sg):
    beta = dogleg(*top[1:], *bot[1:])
    a, b = tdir(*top[1:]), tdir(*bot[1:])
    if L == 0:
        return T * exp(sg * MU * beta) if T >= 0 else T * exp(-sg * MU * beta)

    def geom(s):
        if beta < 1e-12:
            return a, [0.0, 0.0, 0.0]
        phi, sb = beta * (L - s) / L, sin(beta)
        t = [(sin(beta - phi) * x + sin(phi) * y) / sb for x, y in zip(a, b)]
        dt = [beta / L * (-cos(beta - phi) * x + cos(phi) * y) / sb for x, y in zip(a, b)]
        return t, dt

    def rhs(s, T):
        t, dt = geom(s)
        f = [W * ((j == 2) - t[2] * t[j]) + T * dt[j] for j in range(3)]
        return W * t[2] + sg * MU * sqrt(sum(x * x for x in f))

    n = max(1, int(round(L / STEP)))
    h, s = L / n, 0.0
    for _ in range(n):
        k1 = rhs(s, T)
        k2 = rhs(s + h / 2, T + h / 2 * k1)
        k3 = rhs(s + h / 2, T + h / 2 * k2)
        k4 = rhs(s + h, T + h * k3)
        T += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        s += h
    return T


def surface(path, sg):
    T = 0.0
    for k in range(len(path) - 1, 0, -1):
        T = interval(T, path[k - 1], path[k], path[k][0] - path[k - 1][0], sg)
    return T


path, tvd0 = stations()
# the build from vertical reaches the first station's TVD
print("TVD at the first station %.6f m (tie-in 738.7 m)" % tvd_bit(path[:3], tvd0))
print("TVD at the bit %.6f m" % tvd_bit(path, tvd0))
print("w x TVD %.6f N" % (W * tvd_bit(path, tvd0)))
for name, sg in (("pulling out", 1), ("running in", -1), ("static", 0)):
    print("surface hookload %s %.6f N" % (name, surface(path, sg)))
