# bendrig init on the public Volve 15/9-F-11 A survey (designs/, 323
# stations, S-shaped): it lists the builds and the drops, the largest build
# first, and each end lies within two stations of where the inclination
# starts or stops changing.  The script below checks that against the
# survey's own numbers, read from the CSV: the inclinations at the ends, the
# total dogleg by the spherical law of cosines, the factor (length / 10 m),
# and, from the inclinations alone, that the bend captures the change: in
# the 100 m beyond either end the inclination goes on by less than 1 deg in
# the bend's direction, and it has moved by more than 0.5 deg within three
# stations inside each end (so the true start or stop is at most two
# stations away).
set -u
command -v python3 >/dev/null 2>&1 || { echo "skipped: no python3"; exit 77; }
survey="$srcdir/designs/volve-f11a-survey.csv"
"$BENDRIG" init "$survey" --format json >"$TMP/bends.json" || { echo "FAIL: init exited $?"; exit 1; }
python3 - "$survey" "$TMP/bends.json" <<'PY'
import json, math, sys
rows = [l.strip().split(',') for l in open(sys.argv[1]) if l[:1].isdigit()]
md = [float(r[0]) for r in rows]
inc = [float(r[1]) for r in rows]
azi = [float(r[2]) for r in rows]
assert len(md) == 323, len(md)
bends = json.load(open(sys.argv[2]))["sections"]
bad = []
def check(c, what):
    if not c:
        bad.append(what)
def dogleg(k):
    i1, i2 = math.radians(inc[k - 1]), math.radians(inc[k])
    da = math.radians(azi[k] - azi[k - 1])
    c = math.cos(i1) * math.cos(i2) + math.sin(i1) * math.sin(i2) * math.cos(da)
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))
kinds = [b["kind"] for b in bends if b["kind"] in ("build", "drop")]
check(kinds.count("build") >= 2 and kinds.count("drop") >= 2, "two builds and two drops: %s" % kinds)
check(bends[0]["kind"] == "build", "a build first")
builds = [b for b in bends if b["kind"] == "build"]
rise = lambda b: b["inclination_to"] - b["inclination_from"]
check(rise(bends[0]) == max(rise(b) for b in builds), "the largest build first")
for b in bends:
    name = "%s %g-%g" % (b["kind"], b["from"], b["to"])
    a, z = md.index(b["from"]), md.index(b["to"])
    check(abs(b["inclination_from"] - inc[a]) < 1e-9 and abs(b["inclination_to"] - inc[z]) < 1e-9,
          name + ": inclinations of the survey at its ends")
    dl = sum(dogleg(k) for k in range(a + 1, z + 1))
    check(abs(b["dogleg"] - dl) < 1e-6 * dl, name + ": dogleg %g, survey %g" % (b["dogleg"], dl))
    check(abs(b["factor"] - (b["to"] - b["from"]) / 10) < 1e-9, name + ": factor")
    if b["kind"] == "turn":
        continue
    s = 1 if b["kind"] == "build" else -1
    check(s * (inc[z] - inc[a]) > 0, name + ": inclination moves its way")
    before = [inc[k] for k in range(len(md)) if b["from"] - 100 <= md[k] < b["from"]]
    after = [inc[k] for k in range(len(md)) if b["to"] < md[k] <= b["to"] + 100]
    check(all(s * (inc[a] - v) <= 1 for v in before), name + ": no change before its start")
    check(all(s * (v - inc[z]) <= 1 for v in after), name + ": no change after its end")
    check(s * (inc[a + 3] - inc[a]) > 0.5, name + ": changing within two stations of its start")
    check(s * (inc[z] - inc[z - 3]) > 0.5, name + ": changing within two stations of its end")
for b in bends:
    print("%-5s %7.1f %7.1f %6.2f %6.2f %6.2f" % (b["kind"], b["from"], b["to"],
          b["inclination_from"], b["inclination_to"], b["dogleg"]))
if bad:
    print("FAIL:", "; ".join(bad))
    sys.exit(1)
PY
