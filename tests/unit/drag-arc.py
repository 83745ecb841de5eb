#!/usr/bin/env python3
"""Independent check of the 3D soft-string on minimum-curvature arcs (issue 17
item 10), no numpy.  The path used in test-drag.c: stations 90 m apart turning
140 deg in azimuth at 1-6 deg inclination; w = 100 N/m, T_bottom = 10000 N,
mu = 0.3.  The tangent moves on the great circle between the station
directions (slerp); dT/ds = w t_z + sg mu |w (z - t_z t) + T dt/dMD|, s up.
Integrated with RK4 at 20000 steps per interval; prints the top tension
pulling out (sg = +1), running in (sg = -1), and frictionless with its closed
form w * dTVD (minimum curvature TVD, ratio factor 2/beta tan(beta/2)).
Also prints the same with inclination and azimuth linear in MD, the old
interpolation, to show the size of the difference."""
from math import sin, cos, acos, sqrt, tan, radians

ST = [(0.0, 1.0, 0.0), (90.0, 6.0, 140.0), (180.0, 1.0, 280.0), (270.0, 6.0, 60.0)]
W, TB, MU, N = 100.0, 10000.0, 0.3, 20000


def tdir(i, a):
    return [sin(i) * cos(a), sin(i) * sin(a), cos(i)]


def dogleg(i1, a1, i2, a2):
    c = cos(i2 - i1) - sin(i1) * sin(i2) * (1 - cos(a2 - a1))
    return acos(max(-1.0, min(1.0, c)))


def arc(top, bot, beta, L, s):
    """tangent and d tangent / dMD at s (measured up from the bottom)."""
    phi = beta * (L - s) / L
    sb = sin(beta)
    t = [(sin(beta - phi) * a + sin(phi) * b) / sb for a, b in zip(top, bot)]
    dt = [beta / L * (-cos(beta - phi) * a + cos(phi) * b) / sb for a, b in zip(top, bot)]
    return t, dt


def linear(i1, a1, i2, a2, L, s):
    u = (L - s) / L
    inc, azi = i1 + (i2 - i1) * u, a1 + (a2 - a1) * u
    di, da = (i2 - i1) / L, (a2 - a1) / L
    t = tdir(inc, azi)
    dt = [cos(inc) * cos(azi) * di - sin(inc) * sin(azi) * da,
          cos(inc) * sin(azi) * di + sin(inc) * cos(azi) * da, -sin(inc) * di]
    return t, dt


def rhs(geom, s, T, sg):
    t, dt = geom(s)
    f = [W * ((j == 2) - t[2] * t[j]) + T * dt[j] for j in range(3)]
    return W * t[2] + sg * MU * sqrt(sum(x * x for x in f))


def top_tension(sg, exact):
    T = TB
    for k in range(len(ST) - 1, 0, -1):
        m1, i1, a1 = ST[k - 1]
        m2, i2, a2 = ST[k]
        i1, a1, i2, a2 = radians(i1), radians(a1), radians(i2), radians(a2)
        L = m2 - m1
        if exact:
            beta = dogleg(i1, a1, i2, a2)
            geom = lambda s, A=tdir(i1, a1), B=tdir(i2, a2), b=beta, L=L: arc(A, B, b, L, s)
        else:
            geom = lambda s, L=L, v=(i1, a1, i2, a2): linear(*v, L, s)
        h, s = L / N, 0.0
        for _ in range(N):
            k1 = rhs(geom, s, T, sg)
            k2 = rhs(geom, s + h / 2, T + h / 2 * k1, sg)
            k3 = rhs(geom, s + h / 2, T + h / 2 * k2, sg)
            k4 = rhs(geom, s + h, T + h * k3, sg)
            T += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            s += h
    return T


def dtvd():
    tot = 0.0
    for (m1, i1, a1), (m2, i2, a2) in zip(ST, ST[1:]):
        i1, a1, i2, a2 = radians(i1), radians(a1), radians(i2), radians(a2)
        b = dogleg(i1, a1, i2, a2)
        rf = 2 / b * tan(b / 2) if b > 1e-12 else 1.0
        tot += (m2 - m1) / 2 * (cos(i1) + cos(i2)) * rf
    return tot


if __name__ == "__main__":
    for name, sg in (("out", 1), ("in", -1), ("static", 0)):
        ex, li = top_tension(sg, True), top_tension(sg, False)
        print("%-6s arc %.6f N  linear %.6f N  (linear/arc - 1 = %+.3f %%)"
              % (name, ex, li, 100 * (li / ex - 1)))
    print("w * dTVD + T_bottom = %.9f N" % (W * dtvd() + TB))
