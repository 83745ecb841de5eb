# The project stands on its own (issue 18): no tracked file outside .ci/
# refers to the development tree's shared folder or to an absolute path of
# the machine it was written on.  From a tarball (no git), every file is
# checked.
set -u
cd "$srcdir" || exit 1
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files -z | grep -zv '^\.ci/' | xargs -0 grep -n -I -E '\.\./shared|/work/(main|shared|wt-)' >"$TMP/hits"
else
    find . -type f ! -path './.ci/*' ! -path './_build/*' ! -path './_inst/*' -print0 |
        xargs -0 grep -n -I -E '\.\./shared|/work/(main|shared|wt-)' >"$TMP/hits"
fi
if [ -s "$TMP/hits" ]; then
    echo "files that point outside the project:"; cat "$TMP/hits"; exit 1
fi
exit 0
