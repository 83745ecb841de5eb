# Issue 17 item 9, the messages usage-messages.sh does not pin: a UTF-16
# file without a byte-order mark says so (was "contains NUL bytes"); a file
# of exactly 4194304 bytes is read (was "larger than 4194304 bytes") and one
# byte more is refused; `design -o DIR -- -x.yaml` reads a design whose name
# starts with '-' (was a usage of size).
set -u
fail() { echo "FAIL: $*"; exit 1; }

python3 - "$TMP" <<'PY'
import sys
src = open("robust/survey.csv", encoding="utf-8").read()
open(sys.argv[1] + "/le.csv", "wb").write(src.encode("utf-16-le"))
open(sys.argv[1] + "/be.csv", "wb").write(src.encode("utf-16-be"))
cat = open("robust/catalog.yaml", encoding="utf-8").read()
pad = 4194304 - len(cat.encode()) - 1
open(sys.argv[1] + "/exact.yaml", "w").write(cat + "#" * (pad - 1) + "\n\n")
open(sys.argv[1] + "/over.yaml", "w").write(cat + "#" * pad + "\n\n")
PY
for e in le be; do
    order=little; [ $e = be ] && order=big
    "$BENDRIG" survey "$TMP/$e.csv" >"$TMP/out" 2>"$TMP/err" && fail "UTF-16 $e without BOM read"
    grep -q "error: UTF-16 ($order-endian) text without a byte-order mark" "$TMP/err" ||
        fail "UTF-16 $e: $(cat "$TMP/err")"
    [ -s "$TMP/out" ] && fail "UTF-16 $e: partial output"
done

[ "$(wc -c <"$TMP/exact.yaml")" -eq 4194304 ] || fail "exact.yaml is not 4194304 bytes"
"$BENDRIG" catalog "$TMP/exact.yaml" >"$TMP/out" 2>"$TMP/err" || fail "4 MiB file: $(cat "$TMP/err")"
grep -q "2-3/8 DP 4.85" "$TMP/out" || fail "4 MiB file: catalog not listed"
"$BENDRIG" catalog "$TMP/over.yaml" >/dev/null 2>"$TMP/err"
[ $? = 3 ] || fail "4 MiB + 1 byte: not exit 3"
grep -q "larger than 4194304 bytes" "$TMP/err" || fail "4 MiB + 1: $(cat "$TMP/err")"

mkdir "$TMP/d"
cp ../../designs/c47-buildup.yaml "$TMP/d/-x.yaml"
cp ../../designs/c47-buildup-survey.csv "$TMP/d/"
(cd "$TMP/d" && "$BENDRIG" design -o out -- -x.yaml) >"$TMP/out" 2>"$TMP/err" ||
    fail "design -o out -- -x.yaml: $(cat "$TMP/err")"
[ -s "$TMP/d/out/size.csv" ] || fail "design -- -x.yaml wrote no size.csv"
exit 0
