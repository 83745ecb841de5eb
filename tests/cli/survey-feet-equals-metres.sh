# issue 2: a survey in feet gives the same positions as the same survey in
# metres (survey/feet.csv is survey/vertical.csv with MD converted to ft).
"$BENDRIG" survey survey/vertical.csv --format csv | grep -v '^#' >"$TMP/m" || exit 1
"$BENDRIG" survey survey/feet.csv --format csv | grep -v '^#' >"$TMP/f" || exit 1
diff "$TMP/m" "$TMP/f"
