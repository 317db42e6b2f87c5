#!/usr/bin/env bash
# The test suite on a busy machine: runs the README's whole test command (.ci/run runs exactly it) RUNS times
# in a row (default 3) while one busy process per core (`yes > /dev/null`) competes for the cores, and says how
# many runs failed. No test may depend on the machine's speed or load: the answer must be 0.
#
# Usage: scripts/stress-tests.sh [RUNS]        Logs: build/stress/run-N.log
set -uo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
cores=$(nproc)
mkdir -p build/stress

busy=()
stop_busy() { [ ${#busy[@]} -gt 0 ] && kill "${busy[@]}" 2>/dev/null; wait 2>/dev/null; }
trap stop_busy EXIT
for _ in $(seq "$cores"); do
  yes > /dev/null &
  busy+=($!)
done
echo "stress: ${#busy[@]} busy processes on $cores cores; $runs runs of .ci/run"

failed=0
for run in $(seq "$runs"); do
  start=$(date +%s)
  if ./.ci/run > "build/stress/run-$run.log" 2>&1; then
    verdict=passed
  else
    verdict=FAILED
    failed=$((failed + 1))
  fi
  summary=$(grep -E '^[0-9]+% tests passed' "build/stress/run-$run.log" | tr '\n' ';')
  echo "stress: run $run $verdict in $(( $(date +%s) - start )) s: ${summary:-no ctest summary} (build/stress/run-$run.log)"
done
echo "stress: $failed of $runs runs failed"
[ "$failed" -eq 0 ]
