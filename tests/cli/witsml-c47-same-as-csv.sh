# Issue 15: the WITSML trajectory written from designs/c47-buildup-survey.csv
# (tests/data/witsml/make-witsml.py, independent of bendrig) gives the same
# `bendrig survey --format csv` output as the CSV, in m/dega and in ft/rad,
# picked by uid and by name; only the first line (the file name) differs.
set -e
"$BENDRIG" survey --format csv ../../designs/c47-buildup-survey.csv | tail -n +2 >"$TMP/csv"
"$BENDRIG" survey --format csv --trajectory c47-m witsml/c47-buildup.xml | tail -n +2 >"$TMP/m"
"$BENDRIG" survey --format csv --trajectory 'C-47 build-up (ft, rad)' witsml/c47-buildup.xml |
    tail -n +2 >"$TMP/ft"
# (CSV numbers have every digit: equal to 1e-9 through the ft and rad conversions)
awk -F, -v tol=1e-9 -f ../numcmp.awk "$TMP/csv" "$TMP/m"
awk -F, -v tol=1e-9 -f ../numcmp.awk "$TMP/csv" "$TMP/ft"
# A design's survey: takes the .xml like the .csv: the same sizing.
sed "s|survey: { file: c47-buildup-survey.csv }|survey: { file: $PWD/witsml/c47-buildup.xml, trajectory: c47-ft }|" \
    ../../designs/c47-buildup.yaml >"$TMP/c47-witsml.yaml"
grep -q 'c47-buildup.xml' "$TMP/c47-witsml.yaml"
cp ../../designs/c47-buildup.yaml "$TMP/c47-csv.yaml"
cp ../../designs/c47-buildup-survey.csv "$TMP/"
"$BENDRIG" size --format csv "$TMP/c47-csv.yaml" >"$TMP/size-csv"
"$BENDRIG" size --format csv "$TMP/c47-witsml.yaml" >"$TMP/size-witsml"
awk -F, -v tol=1e-9 -f ../numcmp.awk "$TMP/size-csv" "$TMP/size-witsml"
