# The simulation's cost is estimated before integrating and a run over the
# budget (SIMCOST_DEFAULT_BUDGET = 1e9 block-steps; --budget N) is refused at
# once, naming the key that sets the cost (issue 17 item 5).  Each of these
# ran minutes to hours before ending "integrator needs more than 200000000
# steps".  The stiff cases (k_tanh, spring) bound an explicit stepper's step
# and are run with --stepper rk8pd; the implicit stepper (which auto picks
# for them) is bounded by the output and hold intervals only.
set -u
fail() { echo "FAIL: $*"; exit 1; }
base=fit/small.yaml
refused() { # NAME KEY SED-EXPRESSION [OPTIONS]: the edited design is refused within 10 s naming KEY
    sed "$3" "$base" >"$TMP/$1.yaml"
    cp fit/small-log.csv "$TMP/"
    timeout 10 "$BENDRIG" simulate "$TMP/$1.yaml" ${4:-} >"$TMP/out" 2>"$TMP/err"
    rc=$?
    [ "$rc" = 3 ] || fail "$1: exit $rc, want 3 (124 = it ran): $(cat "$TMP/err")"
    grep -q "over the budget of 1e+09: $2" "$TMP/err" || fail "$1 said $(cat "$TMP/err")"
    [ -s "$TMP/out" ] && fail "$1 printed a result"
    return 0
}
refused hold "simulation.hold_interval" 's|^  output_interval: 0.01 s|  output_interval: 0.01 s\n  block_motion: stepwise\n  hold_interval: 1e-12 s|'
refused k_tanh "simulation.friction.k_tanh" 's|friction: { law: resisting, mu: 0.27 }|friction: { law: coulomb, mu: 0.27, k_tanh: 1e12 }|' "--stepper rk8pd"
refused spring "simulation.chain spring" 's|spring: 277310 N/m }|spring: 1e20 N/m }|' "--stepper rk8pd"

# The override: a tiny budget refuses the ordinary run, the default runs it.
"$BENDRIG" simulate "$base" --budget 100 >/dev/null 2>"$TMP/err"
[ $? = 3 ] || fail "--budget 100 did not refuse"
grep -q "over the budget of 1e+02: simulation.output_interval" "$TMP/err" || fail "--budget 100 said $(cat "$TMP/err")"
"$BENDRIG" simulate "$base" >/dev/null || fail "the ordinary run was refused"
"$BENDRIG" simulate "$base" --budget 1e4 >/dev/null || fail "--budget 1e4 refused a 1.2e3 run"
"$BENDRIG" simulate "$base" --budget -5 >/dev/null 2>&1
[ $? = 2 ] || fail "--budget -5 accepted"
exit 0
