# issue 2: a survey in feet gives the same positions as the same survey in
# metres (survey/feet.csv is survey/vertical.csv with MD converted to ft).
"$BENDRIG" survey survey/vertical.csv --format csv | grep -v '^#' >"$TMP/m" || exit 1
"$BENDRIG" survey survey/feet.csv --format csv | grep -v '^#' >"$TMP/f" || exit 1
# (CSV numbers have every digit: equal to 1e-8: the file's feet have 10 digits)
awk -F, -v tol=1e-8 -f ../numcmp.awk "$TMP/m" "$TMP/f"
