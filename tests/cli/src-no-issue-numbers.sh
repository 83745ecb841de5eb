# src/ holds no issue numbers ("issue 12", "issue F4"): a comment says what
# the code does; when and why it changed is git log's (doc/hacking.md).
set -u
hits=$(grep -rnE -i 'issues? (#?[0-9]+|F[0-9]+)' "$srcdir/src" --include='*.c' --include='*.h')
[ -z "$hits" ] || { echo "issue numbers in src/:"; echo "$hits"; exit 1; }
echo "src/: no issue numbers"
