# A spring the bill orders gives its rate: from the billed wire diameter d,
# coil OD and coil count n, an extension spring's rate is
#   k = G d^4 / (8 D^3 n),  D = OD - d (mean coil diameter),
# G = 79.3 GPa (music wire; Shigley, Mechanical Engineering Design, eq.
# 10-9).  Recomputed here, in python, for every spring of the bill of C-47,
# its field-unit bill excepted, and of a stiff rigid-link design, within the
# bill's printed precision (wire and OD to 0.1 mm: about 3 % on k).
set -eu
for d in ../../designs/c47-buildup.yaml sim/c47-lab.yaml; do
    "$BENDRIG" check "$d" --table bill >>"$TMP/bill.txt" 2>/dev/null || true
done
python3 - "$TMP/bill.txt" <<'PY'
import re, sys
G = 79.3e9
n_checked = 0
for line in open(sys.argv[1]):
    m = re.search(r'(\d+(?:\.\d+)?) N/m, .*wire (\d+(?:\.\d+)?) (m|mm), coil OD (\d+(?:\.\d+)?) (m|mm), (\d+) coils?', line)
    if not m:
        continue
    k = float(m.group(1))
    d = float(m.group(2)) * (1e-3 if m.group(3) == 'mm' else 1)
    od = float(m.group(4)) * (1e-3 if m.group(5) == 'mm' else 1)
    n = int(m.group(6))
    D = od - d
    k_geom = G * d**4 / (8 * D**3 * n)
    # precision of the printed d and OD: half a unit of the last digit
    dd = 0.5e-4 if m.group(3) == 'm' else 0.05e-3
    tol = 4 * dd / d + 3 * 2 * dd / D + 0.005
    assert abs(k_geom / k - 1) <= tol, (line.strip()[:120], k, k_geom, tol)
    n_checked += 1
assert n_checked >= 3, n_checked
print("springs checked:", n_checked)
PY
