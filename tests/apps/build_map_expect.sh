# Sourced by the build-map CLI tests: a scratch folder ($work, removed on exit), pass/fail counts
# and the checks of one command's exit code and stderr.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0

pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

expect() {  # expect NAME RC COMMAND...: exit code exactly RC; on failure one line on stderr
  local name=$1 want=$2; shift 2
  "$@" >"$work/out" 2>"$work/err"
  local rc=$? lines
  lines=$(grep -cv '^build-map: ' "$work/err")  # progress lines aside
  if [ $rc -eq "$want" ] && { [ "$want" = 0 ] || [ "$lines" -eq 1 ]; }; then pass; else
    fail "$name (exit $rc, want $want; stderr $lines lines)"; cat "$work/err"; fi
}
err_has() {  # err_has NAME TEXT: the last command's stderr holds TEXT
  if grep -qF -- "$2" "$work/err"; then pass; else fail "$1: stderr lacks '$2'"; cat "$work/err"; fi
}
