# -o writes the JSON atomically; the chord values are Appendix D's to 5e-4
# (catalog mass, doc/validation.md, Sizing).
set -e
"$BENDRIG" drag ../../designs/c47-buildup.yaml --model chord --format json -o "$TMP/d.json"
grep -q '"model":"chord","op":"out","pipes":\[{"pipe":"2-3/8 DP 4.85","lower":92536' "$TMP/d.json"
[ "$(ls "$TMP")" = "d.json" ]
