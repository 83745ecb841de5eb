# Compare flattened JSON (json-flat.awk output, "path<TAB>value") with an
# expectation file of lines "path|want|tolerance|how|source", how = rel
# (relative), abs (absolute) or round (the value rounds to want).  Prints one
# line per expectation and exits 1 when any fails or is missing.
function fabs(x) { return x < 0 ? -x : x }
BEGIN { FS = "\t" }
FNR == NR {
    if ($0 ~ /^#/ || $0 == "") next
    n = split($0, f, "|")
    np++; path[np] = f[1]; want[np] = f[2] + 0; tol[np] = f[3] + 0; how[np] = f[4]; src[np] = f[5]
    next
}
{ got[$1] = $2 }
END {
    bad = 0
    for (i = 1; i <= np; i++) {
        p = path[i]
        if (!(p in got)) { printf "missing %s\n", p; bad++; continue }
        g = got[p] + 0; w = want[i]
        if (how[i] == "rel") ok = fabs(w == 0 ? g : (g - w) / w) <= tol[i]
        else if (how[i] == "abs") ok = fabs(g - w) <= tol[i]
        else ok = (int(g + (g < 0 ? -0.5 : 0.5)) == w)
        printf "%s %s = %.10g, want %s (%s %s; %s)\n", ok ? "ok" : "FAIL", p, g, w, how[i], tol[i], src[i]
        if (!ok) bad++
    }
    exit bad ? 1 : 0
}
