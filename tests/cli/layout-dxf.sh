# bendrig layout --format dxf (issue 15): the rig sheet's geometry as DXF R12
# in mm at 1:1.  tests/unit/dxf-roundtrip.py parses it back on its own and
# checks it is well-formed, that the bent pipe's centre line (ARC/LINE on
# BENT_PIPE) is continuous, sums to the sizing's lab bent pipe length and
# ends at the sized profile's last point (0.1 mm), and that the blocks on
# CHAIN_BLOCKS are the sized block length (0.1 mm).  The sizing is
# `bendrig size --format json` (size.csv's numbers at full precision).
# ezdxf (Debian python3-ezdxf) reads it too when installed: never required.
set -e
py="$srcdir/tests/unit/dxf-roundtrip.py"
d=../../designs/c47-buildup.yaml
"$BENDRIG" size "$d" --format json >"$TMP/size.json"
"$BENDRIG" layout "$d" --pair "2-3/8 DP 4.85,2-7/8 DP 6.85" --format dxf -o "$TMP/a.dxf"
python3 "$py" "$TMP/a.dxf" "$TMP/size.json" "2-3/8 DP 4.85" "2-7/8 DP 6.85"
# a chain longer than the bent pipe (blocks past it, into the horizontal pipe)
"$BENDRIG" layout "$d" --pair "2-3/8 DP 4.85,2-3/8 DP 4.85" -o "$TMP/b.dxf"
python3 "$py" "$TMP/b.dxf" "$TMP/size.json" "2-3/8 DP 4.85" "2-3/8 DP 4.85"
# the Volve-like design, whose chain fails 'inside'
"$BENDRIG" size render/volve-f12.yaml --format json >"$TMP/v.json"
"$BENDRIG" layout render/volve-f12.yaml --pair "5 DP 19.50,2-3/8 DP 4.85" -o "$TMP/v.dxf"
python3 "$py" "$TMP/v.dxf" "$TMP/v.json" "5 DP 19.50" "2-3/8 DP 4.85"
# stdout with -o -, byte for byte the file
"$BENDRIG" layout "$d" --pair "2-3/8 DP 4.85,2-7/8 DP 6.85" --format dxf -o - >"$TMP/s.dxf"
cmp "$TMP/a.dxf" "$TMP/s.dxf"
# without -o: layout.dxf in the working directory
(cd "$TMP" && "$BENDRIG" layout "$OLDPWD/$d" --format dxf && test -s layout.dxf)
# a bad design leaves no file and no partial one
rc=0
"$BENDRIG" layout bad/no-such-file.yaml --format dxf -o "$TMP/bad.dxf" 2>"$TMP/err" || rc=$?
test "$rc" != 0
test ! -e "$TMP/bad.dxf"
test -z "$(ls "$TMP" | grep 'bad.dxf')"
if /usr/bin/python3 -c 'import ezdxf' 2>/dev/null; then
    /usr/bin/python3 - "$TMP/a.dxf" <<'PY'
import sys
from ezdxf import recover
doc, auditor = recover.readfile(sys.argv[1])
assert doc.dxfversion == "AC1009", doc.dxfversion
assert doc.header.get("$INSUNITS") == 4
assert not auditor.errors, auditor.errors
assert len(doc.modelspace().query('ARC[layer=="BENT_PIPE"]')) > 0
PY
fi
