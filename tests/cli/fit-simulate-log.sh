# A log written by `bendrig simulate` (time [s], bpos [m], hkl [N]) is a rig
# log: fitting it back gives the simulation's own mu and damping.
set -e
sed '/^measurements:/,$d' fit/small.yaml >"$TMP/sim.yaml"
"$BENDRIG" simulate "$TMP/sim.yaml" -o "$TMP/hkl.csv"
head -2 "$TMP/hkl.csv"
"$BENDRIG" fit fit/small.yaml --log "$TMP/hkl.csv" --format csv >"$TMP/fit.csv"
cat "$TMP/fit.csv"
awk -F, '$1=="friction"{f=$3} $1=="damping"{d=$3}
  END { ef=(f-0.27)/0.27; ed=(d-800)/800; if (ef<0) ef=-ef; if (ed<0) ed=-ed;
        printf "rel err mu %.3g damping %.3g\n", ef, ed; exit !(ef < 1e-4 && ed < 1e-4) }' "$TMP/fit.csv"
