# Issue 15: every CSV the commands write is tidy (tests/tidy-csv.py, which
# does not use bendrig's code): one table per file, unique column names, no
# unit inside a number's cell; and numbers are in full, not at the table's
# digits.
set -e
command -v python3 >/dev/null || { echo "no python3: skipped"; exit 0; }
D=../../designs/c47-buildup.yaml
n=0
run() {
    n=$((n + 1))
    "$BENDRIG" "$@" --format csv >"$TMP/$n.csv" || test $? = 1
}
for t in candidates equiv chains; do run size $D --table $t; done
for t in checks similarity bill; do run check $D --table $t; done
run check $D --units field
run drag $D
run drag $D --compare
run drag $D --stations
run flatten $D
run survey ../../designs/c47-buildup-survey.csv
run catalog
run fit fit/small.yaml
run simulate ../../designs/thesis-chain.yaml
python3 ../tidy-csv.py "$TMP"/*.csv
# the main job's tables too
"$BENDRIG" design $D -o "$TMP/out" >/dev/null
python3 ../tidy-csv.py "$TMP"/out/*.csv
# Full precision: lab weight = section weight / factor (66.8 = 668 m / 10 m,
# thesis Appendix D) to the last digits, which the table's 72.18 kg is not.
python3 - "$TMP/1.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for r in rows:
    w, lw = float(r["weight [kg]"]), float(r["lab weight [kg]"])
    assert abs(lw - w / 66.8) <= 1e-12 * lw, (r["pipe"], lw, w / 66.8)
    assert len(r["lab weight [kg]"].replace(".", "")) > 10, r["lab weight [kg]"]
PY
