# Shared by the shell tests: sourced after `glint` is set. Makes $tmp (gone
# at exit) and gives fail, run, expect_out, expect_error, near, work_folder
# and finish.
failures=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# run ARGS...: sets $out, $err, $rc
run() {
    "$glint" "$@" >"$tmp/out" 2>"$tmp/err"
    rc=$?
    out=$(cat "$tmp/out")
    err=$(cat "$tmp/err")
}

# expect_out EXPECTED ARGS...: exit 0, stdout exactly EXPECTED, stderr empty
expect_out() {
    local want=$1
    shift
    run "$@"
    [ "$rc" -eq 0 ] || fail "glint $*: exit $rc, stderr: $err"
    [ "$out" = "$want" ] || fail "glint $*: stdout '$out', want '$want'"
    [ -z "$err" ] || fail "glint $*: unexpected stderr: $err"
}

# expect_error STATUS PATTERN ARGS...: exit STATUS, nothing on stdout,
# stderr matching the grep -E PATTERN; then after_error ARGS... when the
# test defines it (to check that no file was left, say).
expect_error() {
    local status=$1 pattern=$2
    shift 2
    run "$@"
    [ "$rc" -eq "$status" ] || fail "glint $*: exit $rc, want $status (stderr: $err)"
    [ -z "$out" ] || fail "glint $*: stdout should be empty on error, got '$out'"
    grep -qE -e "$pattern" <<<"$err" || fail "glint $*: stderr '$err' does not match /$pattern/"
    if declare -F after_error >/dev/null; then after_error "$@"; fi
}

# work_folder: the test goes on in $work, an empty folder under $tmp, with
# glint's path made absolute first. left lists the folder's files, one line,
# sorted; clean empties it; after_error fails when a refused command left a
# file there, then empties it.
work_folder() {
    case $glint in /*) ;; *) glint=$PWD/$glint ;; esac
    work=$tmp/work
    mkdir "$work"
    cd "$work" || exit 1
    left() { (cd "$work" && find . -mindepth 1 | sed 's|^\./||' | sort | tr '\n' ' '); }
    clean() { rm -rf "${work:?}"/* "$work"/.[!.]* 2>/dev/null; }
    after_error() {
        [ -z "$(left)" ] || fail "glint $*: left files behind: $(left)"
        clean
    }
}

# near GOT WANT REL: |got - want| <= rel * |want| + 1e-12 (awk's doubles)
near() {
    awk -v g="$1" -v w="$2" -v r="$3" 'BEGIN { d = g - w; if (d < 0) d = -d; a = w < 0 ? -w : w; exit !(d <= r * a + 1e-12) }'
}

# finish NAME: the summary line and the exit status
finish() {
    if [ "$failures" -ne 0 ]; then
        echo "$failures failure(s)"
        exit 1
    fi
    echo "$1: all checks passed"
    exit 0
}
