# awk -F, -v tol=T -f numcmp.awk A B: exit 0 when CSV files A and B have the
# same lines and fields, numbers equal within tol (relative to the larger, or
# absolute below 1), text equal.  For outputs that go through a unit
# conversion (ft, rad) and so differ in the last of 17 digits.
NR == FNR { a[FNR] = $0; na = FNR; next }
{
    nb = FNR
    if (!(FNR in a)) { print "extra line " FNR ": " $0; bad = 1; exit }
    n = split(a[FNR], f, FS)
    if (n != NF) { print "line " FNR ": " n " fields against " NF; bad = 1; exit }
    for (i = 1; i <= NF; i++) {
        if (f[i] == $i) continue
        if (f[i] ~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/ && $i ~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) {
            d = f[i] - $i; if (d < 0) d = -d
            m = f[i] < 0 ? -f[i] : f[i]; if (m < 1) m = 1
            if (d <= tol * m) continue
        }
        print "line " FNR " field " i ": " f[i] " against " $i; bad = 1; exit
    }
}
END { if (!bad && na != nb) { print na " lines against " nb; bad = 1 } exit bad }
