# Every command that simulates takes --budget N and --max-steps N (issue 17
# item 5) and refuses, before integrating, a run whose estimated cost is over
# it, with the message located at the design key that sets the cost.  The
# fit's rig log of 10000 hourly samples (3.6e7 s, built here) is refused at
# measurements.logs; design -o DIR writes nothing when its simulation is
# refused.
set -u
fail() { echo "FAIL: $*"; exit 1; }
refuse() { # WHERE-REGEX COMMAND...: exit 3 at WHERE, nothing on stdout
    want=$1; shift
    timeout 10 "$BENDRIG" "$@" >"$TMP/out" 2>"$TMP/err"
    rc=$?
    [ "$rc" = 3 ] || fail "$*: exit $rc, want 3 (124 = it ran): $(cat "$TMP/err")"
    grep -q "^bendrig: $want: error: the simulation would take about" "$TMP/err" ||
        fail "$* said $(cat "$TMP/err")"
    [ -s "$TMP/out" ] && fail "$* printed a result"
    return 0
}
# the fit's log: 10000 hourly samples
cp fit/small.yaml "$TMP/hourly.yaml"
awk 'BEGIN { print "time [s],bpos [m],hkl [N],bottom [N]";
             for (i = 0; i < 10000; i++) printf "%d,%.6f,5300,4200\n", i * 3600, i < 2 ? 0 : 1e-6 * (i - 1) * 3600 }' \
    >"$TMP/small-log.csv"
refuse "$TMP/hourly.yaml:17:9" fit "$TMP/hourly.yaml"
grep -q "over the 10000 samples of the block position (3.59964e+07 s)" "$TMP/err" || fail "hourly: $(cat "$TMP/err")"
# --budget and --max-steps on simulate, fit, design and verify
refuse "fit/small.yaml:15:20" simulate fit/small.yaml --budget 100
refuse "fit/small.yaml:15:20" simulate fit/small.yaml --max-steps 100
refuse "fit/small.yaml:17:9" fit fit/small.yaml --budget 100
refuse "sim/c47-lab.yaml:41:10" design sim/c47-lab.yaml -o "$TMP/D" --max-steps 10
# verify's runs are its own (not the design's simulation block): refused, not located
"$BENDRIG" verify ../../designs/c47-buildup.yaml --budget 100 >"$TMP/out" 2>"$TMP/err"
[ $? = 3 ] && grep -q "over the budget of 1e+02" "$TMP/err" && [ ! -s "$TMP/out" ] ||
    fail "verify --budget 100: $(cat "$TMP/err")"
[ -e "$TMP/D" ] && fail "design wrote $TMP/D when its simulation was refused"
# and the ordinary runs fit in the default budget
"$BENDRIG" simulate fit/small.yaml --budget 1e4 >/dev/null || fail "--budget 1e4 refused a 1.2e3 run"
"$BENDRIG" simulate fit/small.yaml --max-steps 0 >/dev/null 2>&1
[ $? = 2 ] || fail "--max-steps 0 accepted"
"$BENDRIG" survey ../../designs/c47-buildup-survey.csv --budget 10 >/dev/null 2>"$TMP/err"
[ $? = 2 ] && grep -q "survey does not take --budget" "$TMP/err" || fail "survey took --budget: $(cat "$TMP/err")"
exit 0
