# No function in src/ is longer than 150 lines (doc/hacking.md), signature to
# closing brace. The style (doc/hacking.md) puts a function's opening brace alone
# in column 0 and its signature's first line in column 0, so a function runs
# from the last column-0 line that starts a declaration before a lone "{"
# to the next "}" in column 0. Struct and table definitions open with "{"
# at the end of a line and are not counted. Prints each function over the
# limit with its length.
set -u
max=150
bad=$(for f in "$srcdir"/src/*/*.c; do
    awk -v file="${f##*/}" -v max=$max '
        /^[A-Za-z_]/ && depth == 0 { start = NR; sig = $0 }
        /^\{$/ && depth == 0 { depth = 1; next }
        /^\}/ && depth == 1 { n = NR - start + 1; if (n > max) print file ": " n " lines: " sig; depth = 0 }
    ' "$f"
done)
longest=$(for f in "$srcdir"/src/*/*.c; do
    awk '/^[A-Za-z_]/ && d == 0 { s = NR } /^\{$/ && d == 0 { d = 1; next }
         /^\}/ && d == 1 { print NR - s + 1; d = 0 }' "$f"
done | sort -n | tail -n 1)
echo "longest function in src/: $longest lines (limit $max)"
[ -n "$longest" ] && [ "$longest" -gt 20 ] || { echo "found no functions: the style assumption broke"; exit 1; }
[ -z "$bad" ] || { echo "$bad"; exit 1; }
