# A survey of 100000 stations, generated here (not committed): an exact
# quarter circle, 0 -> 90 deg over 10 km at azimuth 30 deg, so R = L/(pi/2) =
# 6366.1977 m.  The trajectory ends at TVD = R, and with friction 0 the drag
# hookload is w R (the weight of the TVD span): w = 4.85 ppf * 1.48816394 *
# 9.81 = 70.80461 N/m, w R = 450755.6 N (issue 7).  The timing check is the
# benchmark, tests/bench/survey100k.sh.
set -u
fail() { echo "FAIL: $*"; exit 1; }
awk 'BEGIN { print "md_m,inc_deg,azi_deg"
             for (i = 0; i < 100000; i++) printf "%.9f,%.9f,30\n", 10000.0 * i / 99999, 90.0 * i / 99999 }' \
    >"$TMP/q.csv"
printf 'survey: q.csv\nsection: { from: 0 m, to: 10000 m }\nfield: { string: 2-3/8 DP 4.85, friction: 0 }\n' \
    >"$TMP/q.yaml"
"$BENDRIG" survey "$TMP/q.csv" --format csv >"$TMP/s.csv" || fail "survey failed"
[ "$(grep -c '^[0-9]' "$TMP/s.csv")" = 100000 ] || fail "survey printed $(grep -c '^[0-9]' "$TMP/s.csv") rows"
tvd=$(tail -n 1 "$TMP/s.csv" | cut -d, -f4)
awk -v t="$tvd" 'BEGIN { exit !(t > 6366.19 && t < 6366.21) }' || fail "TVD at 10 km is $tvd, want 6366.20"
"$BENDRIG" flatten "$TMP/q.csv" --format csv >"$TMP/f.csv" || fail "flatten failed"
"$BENDRIG" drag "$TMP/q.yaml" --format csv >"$TMP/d.csv" || fail "drag failed"
hook=$(sed -n 2p "$TMP/d.csv" | cut -d, -f5)
awk -v h="$hook" 'BEGIN { exit !(h > 450755.6 * 0.9999 && h < 450755.6 * 1.0001) }' ||
    fail "hookload at friction 0 is $hook N, want w R = 450755.6 N"
exit 0
