# What the report's pages say (issue 14), read back with pdftotext:
# - p2 draws the section's own profile and a plan view, and marks the section's ends;
# - p6's bill names a catalog casing by nominal size and weight, and gives the
#   transition and horizontal pipes their lengths;
# - p7 numbers the simulated lab chain as the block table (deepest = 1), names
#   the counterweight and shows one trace per simulated block.
set -e
"$BENDRIG" report render/iscwsa1-casing.yaml -o "$TMP/isc.pdf"
pdftotext -layout "$TMP/isc.pdf" "$TMP/isc.txt"
grep -qF 'Section profile (to scale)' "$TMP/isc.txt"
grep -qF 'Plan view (to scale)' "$TMP/isc.txt"
grep -qF 'Departure from the section top [m]' "$TMP/isc.txt"
# 5-1/2 CSG 17.00: OD 5.5 in, 17.00 ppf, ID 4.892 in = 124.3 mm (API 5CT)
grep -qE '^bent pipe \(casing\) +10 m +5-1/2 in 17.00 ppf \(5-1/2 CSG 17.00\), ID 4.892 in \(124.3 mm\)' "$TMP/isc.txt"
grep -qE '^transition pipe +1 pcs +[0-9]+\.[0-9]{2} m long, radius [0-9.]+ m' "$TMP/isc.txt"
grep -qE '^horizontal pipe \(optional\) +1 pcs +2.00 m long' "$TMP/isc.txt"
# the same casing by OD and ID only (designs/iscwsa1-buildup.yaml): its size, no weight
"$BENDRIG" report ../../designs/iscwsa1-buildup.yaml -o "$TMP/isc2.pdf"
pdftotext -layout "$TMP/isc2.pdf" "$TMP/isc2.txt"
grep -qE '^bent pipe \(casing\) +10 m +OD 5-1/2 in \(139.7 mm\), ID 4.892 in \(124.3 mm\)' "$TMP/isc2.txt"
# sim/c47-lab.yaml: a 4-block 3-1/2 in chain (tests/unit/test-job.c) and its counterweight
"$BENDRIG" report sim/c47-lab.yaml -o "$TMP/lab.pdf"
pdftotext -layout "$TMP/lab.pdf" "$TMP/lab.txt"
tr '\n' ' ' <"$TMP/lab.txt" | tr -s ' ' | grep -qF '5 simulated masses: the counterweight on the lower wireline and the 4 chain blocks, numbered deepest = 1 as in the block table'
grep -qF 'Chain blocks at the start of the trip (deepest = 1)' "$TMP/lab.txt"
for panel in 'Block displacements (upward travel)' 'Block velocities'; do
    grep -A12 -F "$panel" "$TMP/lab.txt" >"$TMP/panel"
    for name in counterweight 'block 1 (deepest)' 'block 2' 'block 3' 'block 4 (top)'; do
        grep -qF "$name" "$TMP/panel"
    done
    if grep -qF 'block 5' "$TMP/panel"; then echo "$panel: a fifth block"; exit 1; fi
done
grep -qF 'Block travel behind the top block' "$TMP/lab.txt"
