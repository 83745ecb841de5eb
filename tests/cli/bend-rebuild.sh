# The bend schedule rebuilds the designed centre line.  An independent
# rebuild (the python below, not bendrig's code) walks `bend --format json`:
# a feed moves the point along the tube's tangent t; a bend of radius R and
# angle a, after turning the bend plane's normal n by the rotation about t,
# moves it by R sin(a) t + R (1 - cos(a)) n and turns t and n by a.  The
# designed profile is the survey's section flattened as bendrig-design(5)
# says (unroll: each interval a planar arc of its length from inc1 to inc2,
# so dz = L (sin i2 - sin i1) / (i2 - i1), dx = L (cos i1 - cos i2) / (i2 - i1)),
# section MD 740.5 to 1408.5 m on a 10 m bent pipe: factor 668 / 10 = 66.8.
# Every distance between two stations must agree to 1 mm (lab scale), which
# keeps the test free of the frame's conventions.
set -u
d=../../designs/c47-buildup.yaml
"$BENDRIG" bend $d --format json >"$TMP/b.json" || { echo "FAIL: bend exited $?"; exit 1; }
python3 - "$TMP/b.json" ../../designs/c47-buildup-survey.csv <<'PY'
import csv, json, math, sys
sched = json.load(open(sys.argv[1]))
top, bottom, lab = 740.5, 1408.5, 10.0
factor = (bottom - top) / lab
rows = [r for r in csv.reader(l for l in open(sys.argv[2]) if not l.startswith('#'))][1:]
st = [(float(r[0]), math.radians(float(r[1]))) for r in rows]
st = [s for s in st if top - 1e-9 <= s[0] <= bottom + 1e-9]
assert abs(st[0][0] - top) < 1e-9 and abs(st[-1][0] - bottom) < 1e-9, "section ends on stations"
# the designed profile (field scale), then scaled by the factor
des = [((0.0), (0.0, 0.0))]
x = z = 0.0
for (m1, i1), (m2, i2) in zip(st, st[1:]):
    L = m2 - m1
    if abs(i2 - i1) < 1e-12:
        dx, dz = L * math.sin(i1), L * math.cos(i1)
    else:
        dx = L * (math.cos(i1) - math.cos(i2)) / (i2 - i1)
        dz = L * (math.sin(i2) - math.sin(i1)) / (i2 - i1)
    x, z = x + dx, z + dz
    des.append(((m2 - top) / factor, (x / factor, z / factor)))
# the rebuild from the schedule, in 3D
def add(p, q, k): return [p[i] + k * q[i] for i in range(3)]
def cross(a, b): return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]
i0 = math.radians(sched["start_inclination"])
p, t, n = [0.0, 0.0, 0.0], [math.sin(i0), 0.0, math.cos(i0)], [math.cos(i0), 0.0, -math.sin(i0)]
md, pts, bad = 0.0, [(0.0, p)], 0
for k, b in enumerate(sched["bends"]):
    p = add(p, t, b["feed"]); md += b["feed"]; pts.append((md, p))
    f = math.radians(b["rotation"]); c = cross(t, n)
    n = [math.cos(f) * n[i] + math.sin(f) * c[i] for i in range(3)]
    a, R = math.radians(b["angle"]), b["radius"]
    p = [p[i] + R * math.sin(a) * t[i] + R * (1 - math.cos(a)) * n[i] for i in range(3)]
    t, n = ([math.cos(a) * t[i] + math.sin(a) * n[i] for i in range(3)],
            [-math.sin(a) * t[i] + math.cos(a) * n[i] for i in range(3)])
    md += R * a; pts.append((md, p))
    if max(abs(p[i] - b["end"][i]) for i in range(3)) > 1e-6:
        print("FAIL: bend %d: its end %s, rebuilt %s" % (k + 1, b["end"], p)); bad += 1
pts.append((md + sched["tail"], add(p, t, sched["tail"])))
reb = []
for m, _ in des:
    near = [q for mm, q in pts if abs(mm - m) < 1e-6]
    if not near:
        print("FAIL: no tangent point at lab MD %.6f m" % m); sys.exit(1)
    reb.append(near[0])
worst = 0.0
for i in range(len(des)):
    for j in range(i + 1, len(des)):
        a = math.dist(des[i][1], des[j][1])
        b = math.dist(reb[i], reb[j])
        worst = max(worst, abs(a - b))
        if abs(a - b) > 0.001:
            print("FAIL: stations %d-%d: designed %.6f m, rebuilt %.6f m" % (i, j, a, b)); bad += 1
print("%d stations, %d distances, worst difference %.3g m" % (len(des), len(des) * (len(des) - 1) // 2, worst))
sys.exit(1 if bad or len(sched["bends"]) != 24 else 0)
PY
