# Flatten one JSON document into "path value" lines, e.g.
#   candidates.0.lab.upper<TAB>1980.477316
# (strings keep their quotes).  Enough JSON for bendrig's writer: no
# escapes other than \" inside strings.  Used by the size/check CLI tests.
{ text = text $0 "\n" }
END {
    n = length(text); depth = 0; i = 1
    while (i <= n) {
        c = substr(text, i, 1)
        if (c == "{" || c == "[") {
            depth++; kind[depth] = c; idx[depth] = 0; key[depth] = ""
            i++; continue
        }
        if (c == "}" || c == "]") { depth--; i++; continue }
        if (c == ",") { if (kind[depth] == "[") idx[depth]++; i++; continue }
        if (c == ":" || c == " " || c == "\n" || c == "\t") { i++; continue }
        # a scalar: string or bare word
        if (c == "\"") {
            j = i + 1
            while (j <= n && !(substr(text, j, 1) == "\"" && substr(text, j - 1, 1) != "\\")) j++
            tok = substr(text, i, j - i + 1); i = j + 1
        } else {
            j = i
            while (j <= n && substr(text, j, 1) !~ /[,}\] \n]/) j++
            tok = substr(text, i, j - i); i = j
        }
        # an object key is a string followed by ':'
        k = i; while (substr(text, k, 1) == " ") k++
        if (kind[depth] == "{" && substr(text, k, 1) == ":" ) {
            key[depth] = substr(tok, 2, length(tok) - 2); continue
        }
        path = ""
        for (d = 1; d <= depth; d++) {
            part = kind[d] == "{" ? key[d] : idx[d]
            path = path (d > 1 ? "." : "") part
        }
        print path "\t" tok
    }
}
