# bendrig log counts the channels and samples of public TDMS files (npTDMS's
# test data, two written by LabVIEW) and of the made run as an independent
# count from the files' lead-ins and metadata does (tests/data/labview/tdms-count.py).
set -u
fail() { echo "FAIL: $*"; exit 1; }
command -v python3 >/dev/null 2>&1 || exit 77

for f in public/Digital_Input.tdms public/big_endian.tdms public/raw_timestamps.tdms run.tdms; do
    python3 labview/tdms-count.py "labview/$f" >"$TMP/want" || fail "tdms-count.py $f"
    "$BENDRIG" log "labview/$f" --format json >"$TMP/got.json" || fail "bendrig log $f"
    python3 -c '
import json, sys
for c in json.load(open(sys.argv[1]))["channels"]:
    print("%s/%s %d" % (c["group"], c["name"], c["samples"]))' "$TMP/got.json" >"$TMP/got"
    cmp -s "$TMP/want" "$TMP/got" || { diff "$TMP/want" "$TMP/got"; fail "$f: counts differ"; }
done
