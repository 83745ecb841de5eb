# Messages say what is wrong (issue 17 item 9): an option missing its
# argument says so (was "option -o is unknown", and "-\001" for --format at
# the end), too many arguments says "at most", a 70-digit number is a number
# (1.2e69, here beyond the 50 km MD limit), and a UTF-16 survey is read
# (was "contains NUL bytes").
set -u
fail() { echo "FAIL: $*"; exit 1; }
check() { # WANT-FIRST-LINE ARGS...: exit 2 or 3 and that first line of stderr
    want=$1
    shift
    "$BENDRIG" "$@" >"$TMP/out" 2>"$TMP/err"
    rc=$?
    [ "$rc" = 2 ] || [ "$rc" = 3 ] || fail "$*: exit $rc"
    [ "$(head -n 1 "$TMP/err")" = "$want" ] || fail "$*: said $(head -n 1 "$TMP/err")"
}
check "bendrig: option '-o' needs an argument" survey robust/survey.csv -o
check "bendrig: option '--format' needs an argument" survey robust/survey.csv --format
check "bendrig: option '--units' needs an argument" survey robust/survey.csv --units
check "bendrig: option '--bogus' is unknown" survey --bogus robust/survey.csv
check "bendrig: option -x is unknown" survey -x robust/survey.csv
check "bendrig: catalog: expected at most 1 argument, got 2" catalog a b
check "bendrig: survey: expected 1 argument, got 0" survey
n70=1234567890123456789012345678901234567890123456789012345678901234567890
printf 'md [m],inc [deg],azi [deg]\n0,0,0\n%s,5,0\n' "$n70" >"$TMP/n70.csv"
check "bendrig: $TMP/n70.csv:3:1: error: measured depth must be at most 50000 m, got '$n70'" survey "$TMP/n70.csv"

# UTF-16 (both byte orders, with a BOM): read as the UTF-8 file is.
python3 - "$TMP" <<'PY'
import sys
src = open("robust/survey.csv", encoding="utf-8").read()
open(sys.argv[1] + "/le.csv", "wb").write(src.encode("utf-16-le") and b"\xff\xfe" + src.encode("utf-16-le"))
open(sys.argv[1] + "/be.csv", "wb").write(b"\xfe\xff" + src.encode("utf-16-be"))
PY
"$BENDRIG" survey robust/survey.csv | sed 1d >"$TMP/want"
for e in le be; do
    "$BENDRIG" survey "$TMP/$e.csv" >"$TMP/got" 2>"$TMP/err" || fail "UTF-16 $e: $(cat "$TMP/err")"
    sed 1d "$TMP/got" | cmp -s - "$TMP/want" || fail "UTF-16 $e read differently"
done
exit 0
