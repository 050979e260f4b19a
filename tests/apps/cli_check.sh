# Sourced by the CLI tests: `check` and `expect` count into $passed and $failed and use $work.

check() {  # check NAME EXPECTED_RC COMMAND... : the command's exit code and a one-line stderr
  local name=$1 want=$2; shift 2
  "$@" >"$work/out" 2>"$work/err"
  local rc=$? lines
  lines=$(wc -l <"$work/err")
  if { [ "$want" = 0 ] && [ $rc -eq 0 ]; } || { [ "$want" != 0 ] && [ $rc -eq "$want" ] && [ "$lines" -eq 1 ]; }; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: $name (exit $rc, stderr $lines lines)"; cat "$work/err"
  fi
}

expect() {  # expect NAME CONDITION... : the condition (a command) holds
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
