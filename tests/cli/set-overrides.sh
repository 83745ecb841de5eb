# --set KEY=VALUE (issue 16): the same output as the edited YAML, for keys of
# different kinds (a number, a length with its unit, a nested key, an enum, a
# list, a key the file does not have), the file's message for a bad value
# located at the option, and a design read from standard input as '-'.
set -e
D=../../designs/c47-buildup.yaml
cp ../../designs/c47-buildup-survey.csv "$TMP/"
same() { # description, sed script for the file, command, --set args...
    what=$1 script=$2 cmd=$3
    shift 3
    sed "$script" "$D" >"$TMP/edited.yaml"
    grep -q . "$TMP/edited.yaml"
    cmp -s "$D" "$TMP/edited.yaml" && { echo "$what: the sed script changed nothing"; exit 1; }
    "$BENDRIG" $cmd "$TMP/edited.yaml" --format json >"$TMP/want.json" || true
    "$BENDRIG" $cmd "$D" "$@" --format json >"$TMP/got.json" || true
    # The outputs name the design file they read and its provenance (the
    # file's hash, the overrides); compare the rest.
    sed "s#$TMP/edited.yaml#DESIGN#g; s#$D#DESIGN#g; s#,\"provenance\":.*}#}#" "$TMP/want.json" >"$TMP/want"
    sed "s#$TMP/edited.yaml#DESIGN#g; s#$D#DESIGN#g; s#,\"provenance\":.*}#}#" "$TMP/got.json" >"$TMP/got"
    grep -qF "\"overrides\":[\"${1#--set=}\"" "$TMP/got.json" || grep -qF "\"overrides\":[\"$2\"" "$TMP/got.json" ||
        { echo "$what: the provenance does not list the override"; exit 1; }
    if ! cmp -s "$TMP/want" "$TMP/got" || ! test -s "$TMP/got"; then
        echo "$what: --set $* differs from the edited file"; diff "$TMP/want" "$TMP/got" | head -5; exit 1
    fi
}
same "number" 's/^  friction: 0.25$/  friction: 0.3/' size --set field.friction=0.3
same "length with a unit" 's/^  bent_pipe_length: 10 m$/  bent_pipe_length: 12 m/' size \
    --set 'lab.bent_pipe_length=12 m'
same "nested key" 's/id: 4.78 in }/id: 4.5 in }/' check --set 'lab.casing.id=4.5 in'
same "list" 's/^  chain_pipes: .*$/  chain_pipes: [2-7\/8 DP 6.85, 3-1\/2 DP 9.50]/' check \
    '--set=lab.chain_pipes=[2-7/8 DP 6.85, 3-1/2 DP 9.50]'
same "new key (enum)" 's/^section: { from: 740.5 m, to: 1408.5 m }$/section: { from: 740.5 m, to: 1408.5 m, flatten: dogleg }/' \
    size --set section.flatten=dogleg
same "two at once" 's/^  friction: 0.25$/  friction: 0.2/; s/max_mass: 500 kg/max_mass: 100 kg/' check \
    --set field.friction=0.2 --set 'lab.counterweight.max_mass=100 kg'

# A bad value: the file's message, located at the option instead of a line.
sed 's/^  friction: 0.25$/  friction: 1.4/' "$D" >"$TMP/bad.yaml"
rc=0; "$BENDRIG" size "$TMP/bad.yaml" 2>"$TMP/file.err" >/dev/null || rc=$?
test "$rc" = 3
rc=0; "$BENDRIG" size "$D" --set field.friction=1.4 2>"$TMP/set.err" >/dev/null || rc=$?
test "$rc" = 3
msg=$(head -n 1 "$TMP/file.err" | sed 's/^bendrig: [^ ]*:[0-9]*:[0-9]*: //')
test "$(cat "$TMP/set.err")" = "bendrig: --set field.friction=1.4: $msg"
# An unknown key is named with a suggestion, at the option.
rc=0; "$BENDRIG" size "$D" --set field.frictoin=0.3 2>"$TMP/err" >/dev/null || rc=$?
test "$rc" = 3
grep -q "^bendrig: --set field.frictoin=0.3: error: unknown key 'frictoin' in field (did you mean 'friction'?)$" "$TMP/err"
# Malformed, and on a command that reads no design: usage errors.
rc=0; "$BENDRIG" size "$D" --set friction 2>"$TMP/err" >/dev/null || rc=$?
test "$rc" = 2
rc=0; "$BENDRIG" survey ../../designs/c47-buildup-survey.csv --set a=b 2>"$TMP/err" >/dev/null || rc=$?
test "$rc" = 2
grep -q 'applies to commands that read a design' "$TMP/err"

# Standard input: '-' reads the design (paths in it relative to the current folder).
(cd ../../designs && "$BENDRIG" size - --format csv <c47-buildup.yaml) >"$TMP/stdin.csv"
(cd ../../designs && "$BENDRIG" size c47-buildup.yaml --format csv) >"$TMP/file.csv"
cmp "$TMP/stdin.csv" "$TMP/file.csv"
