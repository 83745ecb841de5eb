# The worked example (issue 8 acceptance): designs/fit-example-log.csv was
# synthesized with mu = 0.27, damping 800 N*s/m and 1 % seeded noise; the fit
# must give both back within 2 %, and a noise-free log within 1e-4.
set -e
design=../../designs/fit-example.yaml
"$BENDRIG" fit "$design" --format json >"$TMP/fit.json"
# pull "value" of each parameter out of the one-line JSON
vals=$(sed 's/"name":/\n/g' "$TMP/fit.json" | sed -n 's/^"\([a-z]*\)","value":\([-0-9.e+]*\).*/\1 \2/p')
echo "$vals"
echo "$vals" | awk '$1=="friction"{f=$2} $1=="damping"{d=$2}
  END { ef=(f-0.27)/0.27; ed=(d-800)/800; if (ef<0) ef=-ef; if (ed<0) ed=-ed;
        printf "rel err mu %.3g damping %.3g\n", ef, ed; exit !(ef < 0.02 && ed < 0.02) }'
# the shipped log is what the design and seed make (reproducible)
"$BENDRIG" fit "$design" --synthesize "$TMP/again.csv" --noise 0.01 --seed 8
cmp "$TMP/again.csv" ../../designs/fit-example-log.csv
# noise-free: 1e-4
"$BENDRIG" fit "$design" --synthesize "$TMP/clean.csv" --noise 0
"$BENDRIG" fit "$design" --log "$TMP/clean.csv" --format csv >"$TMP/clean.out"
cat "$TMP/clean.out"
awk -F, '$1=="friction"{f=$3} $1=="damping"{d=$3}
  END { ef=(f-0.27)/0.27; ed=(d-800)/800; if (ef<0) ef=-ef; if (ed<0) ed=-ed;
        printf "noise-free rel err mu %.3g damping %.3g\n", ef, ed; exit !(ef < 1e-4 && ed < 1e-4) }' "$TMP/clean.out"
