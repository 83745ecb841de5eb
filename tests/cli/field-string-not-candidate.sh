# The string in the well is the one studied: with 2-3/8 DP 4.85 taken out of
# C-47's field.candidates, it is sized anyway (as the last candidate), so the
# recommended pair is still 2-3/8 DP 4.85 with the 2-7/8 in chain, as with the
# shipped file, and no 2-7/8 in field pipe is recommended in its place.
set -eu
D=../../designs/c47-buildup.yaml
"$BENDRIG" check "$D" --set 'field.candidates=[2-7/8 DP 6.85, 3-1/2 DP 9.50]' >"$TMP/out"
tail -n 1 "$TMP/out" | grep -qx '5 of 15 pairs pass; best: 2-3/8 DP 4.85 with a 2-7/8 DP 6.85 chain'
grep -q '^bill of materials: 2-3/8 DP 4.85 in the field, 2-7/8 DP 6.85 chain$' "$TMP/out"
"$BENDRIG" size "$D" --set 'field.candidates=[2-7/8 DP 6.85]' --format csv | tail -n 1 |
    grep -q '^2-3/8 DP 4.85,'
