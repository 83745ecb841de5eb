# A catalog casing (lab.casing.pipe) brings its drift; a heavy-weight block is
# cut with its tool joint, whose OD must pass the drift (issue 13 item 4).
# 5-1/2 CSG 17.00: drift 4.767 in; 3-1/2 HWDP tool joint 4.75 in leaves
# 0.017 in (< 3 mm: FAIL); 4 HWDP tool joint 5.25 in does not pass (FAIL).
set -e
"$BENDRIG" check orderable/c47-tool-joint.yaml --units field >"$TMP/out" || true
grep -q '3-1/2 HWDP 25.30            fit    FAIL .*clearance 0.017 in below 0.118 in (drift 4.767 in, tool joint OD 4.750 in)' "$TMP/out"
grep -q '4 HWDP 29.70            fit    FAIL .*tool joint OD 5.250 in does not pass the casing drift 4.767 in' "$TMP/out"
