#!/usr/bin/env bash
# Builds the libFuzzer targets (the fuzz preset: clang, build/fuzz) and runs them.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
#
# SECONDS_PER_TARGET defaults to 60; TARGET is rubric, info_log, binding, locate or archive (default: all).
# Each target runs for that long (libFuzzer -max_total_time, -timeout=10, -rss_limit_mb=2048, one job) on a
# working corpus build/fuzz/corpus/<name>, seeded from tests/fuzz/corpus/<name>; its log goes to
# build/fuzz/logs/<name>.log. Every crash-, timeout-, oom- and leak- artifact is copied into
# tests/fuzz/regressions/<name>/, which the ctest tests fuzz_replay_<name> replay. At the end a table gives
# per target the seconds run, executions, exec/s, final coverage (cov:, ft:) and findings.
#
# tests/fuzz/<name>.dict, when present, is the target's libFuzzer dictionary.
# FUZZ_PARALLEL=N runs N targets at a time (default 1; each is one libFuzzer process).
# FUZZ_BUILD_JOBS=N builds with N jobs (default 2).
# Exit status: 0 when no target found anything, 1 when one did, 2 on a usage or build error.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
all_targets=(rubric info_log binding locate archive)

seconds=60
if [ $# -gt 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then
  seconds="$1"
  shift
fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
  if [[ ! " ${all_targets[*]} " =~ " $t " ]]; then
    echo "fuzz.sh: unknown target '$t' (targets: ${all_targets[*]})" >&2
    exit 2
  fi
done
parallel="${FUZZ_PARALLEL:-1}"
build_jobs="${FUZZ_BUILD_JOBS:-2}"

build="$root/build/fuzz"
cd "$root"
cmake --preset fuzz >/dev/null || { echo "fuzz.sh: configuring the fuzz preset failed" >&2; exit 2; }
fuzzers=()
for t in "${targets[@]}"; do fuzzers+=("${t}_fuzzer"); done
cmake --build "$build" -j"$build_jobs" --target "${fuzzers[@]}" || { echo "fuzz.sh: build failed" >&2; exit 2; }

mkdir -p "$build/logs"

# run_target NAME: one libFuzzer run; leaves its log in build/fuzz/logs/NAME.log.
run_target() {
  local name="$1"
  local corpus="$build/corpus/$name" artifacts="$build/artifacts/$name" log="$build/logs/$name.log"
  rm -rf "$artifacts"  # an earlier run's findings are in tests/fuzz/regressions already
  mkdir -p "$corpus" "$artifacts"
  cp -n "$root/tests/fuzz/corpus/$name"/* "$corpus"/ 2>/dev/null || true
  local dict=()
  [ -f "$root/tests/fuzz/$name.dict" ] && dict=(-dict="$root/tests/fuzz/$name.dict")
  # MESA_SHADER_CACHE_DISABLE as in every test; LSan's suppressions for Debian libraries' own leaks.
  MESA_SHADER_CACHE_DISABLE=true \
  LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" UBSAN_OPTIONS="print_stacktrace=1" \
    "$build/tests/fuzz/${name}_fuzzer" "$corpus" "${dict[@]}" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$artifacts/" >"$log" 2>&1 || true
}

running=0
for t in "${targets[@]}"; do
  echo "fuzz.sh: running ${t}_fuzzer for ${seconds}s (log: build/fuzz/logs/$t.log)"
  run_target "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

found_any=0
printf '\n%-9s %8s %12s %8s %8s %8s  %s\n' target seconds executions exec/s cov ft findings
for t in "${targets[@]}"; do
  log="$build/logs/$t.log"
  artifacts="$build/artifacts/$t"
  regressions="$root/tests/fuzz/regressions/$t"
  mkdir -p "$regressions"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  last="$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -1 || true)"
  cov="$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")"
  ft="$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")"
  ran="$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)"
  findings=()
  for artifact in "$artifacts"/crash-* "$artifacts"/timeout-* "$artifacts"/oom-* "$artifacts"/leak-*; do
    [ -e "$artifact" ] || continue
    cp -n "$artifact" "$regressions/"
    findings+=("$(basename "$artifact")")
  done
  if [ ${#findings[@]} -gt 0 ]; then
    found_any=1
    summary="${#findings[@]}: ${findings[*]} (copied to tests/fuzz/regressions/$t/)"
  elif grep -q '^==[0-9]*==ERROR\|^SUMMARY: \|deadly signal' "$log"; then
    found_any=1
    summary="an error without an artifact: see build/fuzz/logs/$t.log"
  else
    summary="none"
  fi
  printf '%-9s %8s %12s %8s %8s %8s  %s\n' "$t" "${ran:-?}" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" \
    "$summary"
done
exit "$found_any"
