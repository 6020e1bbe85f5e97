#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for a bounded time.
#
#   tests/fuzz/run_fuzzers.sh [SECONDS_PER_TARGET] [TARGET...]
#
# SECONDS_PER_TARGET defaults to 60 (or $FUZZ_SECONDS); targets default to scene msh
# tetgen. The build goes to $FUZZ_BUILD_DIR (default build-fuzz). Each target first
# replays its seeds and tests/fuzz/regressions/<target>/, then fuzzes from a working
# corpus (build-fuzz/corpus/<target>, kept between runs) seeded with the repository's
# own files. Limits: 10 s per input (a hang), 2 GB resident, no single allocation over
# 512 MB. A crash, hang, leak, sanitizer report, uncaught exception or error other
# than the input error saves the input to build-fuzz/artifacts/<target>/ and fails
# the script; keep it as a regression case (tests/end_to_end/fuzz_regression_test.cpp).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
secs=${1:-${FUZZ_SECONDS:-60}}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene msh tetgen world cli)
build=${FUZZ_BUILD_DIR:-$src/build-fuzz}

if ! command -v clang++ >/dev/null; then
  apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends clang libclang-rt-14-dev
fi
mkdir -p "$build"
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DFRACTURE_FUZZ=ON \
  -DFRACTURE_BUILD_TESTS=OFF -DFRACTURE_BUILD_BENCH=OFF >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j2 --target $(printf 'fuzz_%s ' "${targets[@]}")

# Seeds: the repository's own files plus the hostile cases in seeds/ and regressions/.
seed() {
  local t=$1 dir=$build/corpus/$1
  mkdir -p "$dir"
  cp "$here/seeds/$t/"* "$dir/"
  cp "$here/regressions/$t/"* "$dir/" 2>/dev/null || true
  case $t in
    scene) for f in "$src"/scenes/*.yaml "$src"/scenes/*/*.yaml; do cp "$f" "$dir/repo_$(basename "$(dirname "$f")")_$(basename "$f")"; done ;;
    tetgen) { cat "$src/scenes/stability/sliver.node"; printf '\n@ele\n'; cat "$src/scenes/stability/sliver.ele"; } >"$dir/repo_sliver.tet" ;;
  esac
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
report=$(printf '%-8s %12s %10s %8s %8s  %s\n' target executions exec/s corpus new result)
for t in "${targets[@]}"; do
  bin=$build/tests/fuzz/fuzz_$t
  art=$build/artifacts/$t/
  mkdir -p "$art"
  seed "$t"
  log=$build/fuzz_$t.log
  # Replay: every seed and kept regression input, once each.
  if ! "$bin" -rss_limit_mb=2048 -malloc_limit_mb=512 -timeout=10 -artifact_prefix="$art" \
      "$here/seeds/$t/"* $(ls "$here/regressions/$t/"* 2>/dev/null) >"$build/replay_$t.log" 2>&1; then
    tail -30 "$build/replay_$t.log"
    report+=$(printf '\n%-8s %12s %10s %8s %8s  %s' "$t" - - - - "FAILED on a seed or regression input (see $build/replay_$t.log)")
    status=1
    continue
  fi
  max_len=16384
  [ "$t" = scene ] || max_len=8192
  result=clean
  "$bin" "$build/corpus/$t" -dict="$here/$t.dict" -max_total_time="$secs" -max_len=$max_len \
    -rss_limit_mb=2048 -malloc_limit_mb=512 -timeout=10 -artifact_prefix="$art" \
    -print_final_stats=1 -close_fd_mask=1 >"$log" 2>&1 || { result="FAILED (see $log and $art)"; status=1; }
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  added=$(sed -n 's/^stat::new_units_added: *//p' "$log" | tail -1)
  corpus=$(ls "$build/corpus/$t" | wc -l)
  [ "$result" = clean ] || grep -m3 -E 'ERROR|fuzz:|SUMMARY|Test unit written' "$log" || true
  report+=$(printf '\n%-8s %12s %10s %8s %8s  %s' "$t" "${execs:--}" "${rate:--}" "$corpus" "${added:--}" "$result")
done
echo
echo "fuzzing, $secs s per target:"
echo "$report"
exit $status
