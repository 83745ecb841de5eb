# bendrig size designs/c47-buildup.yaml --model chord --format json reproduces
# every number of thesis Appendix D (issue 4 acceptance).  The expectations,
# with their sources and tolerances, are in size/c47-appendix-d.expect.
set -e
"$BENDRIG" size ../../designs/c47-buildup.yaml --model chord --format json >"$TMP/size.json"
# the keys of issue 4, in order, at the start of the document
grep -q '^{"factor":66.8,"trip":{"distance":[^,]*,"velocity":[^}]*},"candidates":\[{"pipe":"2-3/8 DP 4.85","field":{"lower":[^,]*,"upper":[^,]*,"normal":[^,]*,"weight":[^,]*,"stiffness":[^}]*},"lab":{"lower":[^,]*,"upper":[^,]*,"normal":[^,]*,"counterweight":[^,]*,"stiffness":[^,]*,"weight":[^,]*,"chain_lengths":{"2-3/8 DP 4.85":10,' "$TMP/size.json"
awk -f size/json-flat.awk "$TMP/size.json" >"$TMP/flat"
awk -f size/expect.awk size/c47-appendix-d.expect "$TMP/flat"
