# Without -o the results go to ./DESIGNNAME-out/ in the current directory.
set -e
d=$(pwd)/../../designs/c47-buildup.yaml
cd "$TMP"
"$BENDRIG" design "$d" >/dev/null
test -s c47-buildup-out/report.pdf
test -s c47-buildup-out/layout.pdf
