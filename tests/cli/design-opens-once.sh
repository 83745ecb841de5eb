# Issue 11: one run of `bendrig design` loads the design once, so it opens
# the design file, its survey and its catalog once each (it opened each 4
# times when it re-ran size, drag, check and simulate through argv).
# Skipped (passes) when strace is missing or cannot trace here.
set -e
if ! command -v strace >/dev/null 2>&1 || ! strace -o /dev/null true 2>/dev/null; then
    echo "skip: strace is not available"
    exit 0
fi
for design in ../../designs/c47-buildup.yaml sim/c47-lab.yaml; do
    rm -rf "$TMP/D" "$TMP/trace"
    # LeakSanitizer cannot run under ptrace: an ASan build traces without it.
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
        strace -f -e trace=openat -o "$TMP/trace" "$BENDRIG" design "$design" -o "$TMP/D" >/dev/null
    for f in "$design" c47-buildup-survey.csv catalogs/drillpipe.yaml; do
        n=$(grep -v ENOENT "$TMP/trace" | grep -c "\"[^\"]*$(basename "$f")\"" || true)
        if [ "$n" -ne 1 ]; then
            echo "$design: $f opened $n times, want 1"
            exit 1
        fi
    done
done
