#!/usr/bin/env bash
# Run every test of the suite and print one closing line "N passed, N failed".
#
# A test is an executable file: build/host/test_* (host unit tests) or
# test/<area>/test_*.sh / test_*.py (firmware in the simulator, examples,
# tools). Each prints one line per check, "PASS <name>" or "FAIL <name>: why".
# A test that exits non-zero without a FAIL line counts as one failure, so a
# crash is never a silent pass. Two tests run at a time (two cores).
set -u
cd "$(dirname "$0")/.."
LOGS=build/test-logs
rm -rf "$LOGS"; mkdir -p "$LOGS"

tests=$( { ls build/host/test_* 2>/dev/null | grep -v '\.d$\|\.o$'; \
           ls test/*/test_*.sh test/*/test_*.py 2>/dev/null; } | sort)
[ -n "$tests" ] || { echo "run.sh: no tests found" >&2; echo "0 passed, 1 failed"; exit 1; }

run_one() {
  t=$1; log=build/test-logs/$(echo "$t" | tr '/' '_').log
  start=$(date +%s)
  "./$t" >"$log" 2>&1; rc=$?
  echo "RC $rc $(( $(date +%s) - start ))s" >>"$log"
}
export -f run_one
printf '%s\n' $tests | xargs -P 2 -I{} bash -c 'run_one "$@"' _ {}

pass=0; fail=0
for t in $tests; do
  log=$LOGS/$(echo "$t" | tr '/' '_').log
  p=$(grep -c '^PASS ' "$log"); f=$(grep -c '^FAIL ' "$log")
  rc=$(sed -n 's/^RC \([0-9]*\) .*/\1/p' "$log" | tail -n 1)
  secs=$(sed -n 's/^RC [0-9]* \(.*\)$/\1/p' "$log" | tail -n 1)
  if [ "${rc:-1}" != 0 ] && [ "$f" -eq 0 ]; then
    f=1; echo "FAIL $t: exited with status ${rc:-?} (log: $log)"; tail -n 5 "$log" | sed 's/^/    /'
  fi
  if [ "$p" -eq 0 ] && [ "$f" -eq 0 ]; then
    f=1; echo "FAIL $t: reported no check (log: $log)"
  fi
  grep '^FAIL ' "$log" | sed "s|^FAIL |FAIL [$t] |"
  printf '  %-44s %3d passed %3d failed  %s\n' "$t" "$p" "$f" "$secs"
  pass=$((pass + p)); fail=$((fail + f))
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
