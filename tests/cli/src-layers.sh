# src/ is in layer folders, lowest first: base, input, model, study, output,
# render, cli (tests/quality/layers.py).  A file includes headers of its own
# folder or of a folder below, never above; no include circle between files
# (a .c and its .h are one module) nor between folders.  The checker must
# also catch a climb and a circle: it runs on a scratch copy of src/ with one
# injected of each.
set -u
layers=$srcdir/tests/quality/layers.py
python3 "$layers" "$srcdir/src" || exit 1
copy=$TMP/src
cp -R "$srcdir/src" "$copy"
printf '#include "report.h"\n' >>"$copy/model/drag.c"
out=$(python3 "$layers" "$copy") && { echo "a climbing include was not caught"; exit 1; }
echo "$out" | grep -F 'climbs: src/model/drag.c includes report.h of src/render' >/dev/null ||
    { echo "the climb was not named: $out"; exit 1; }
cp "$srcdir/src/model/drag.c" "$copy/model/drag.c"
printf '#include "broomstick.h"\n' >>"$copy/model/drag.h"
out=$(python3 "$layers" "$copy") && { echo "an include circle was not caught"; exit 1; }
echo "$out" | grep -E 'circle between files: .*broomstick.*drag' >/dev/null ||
    { echo "the circle was not named: $out"; exit 1; }
echo "layers: a climb and a circle are caught"
