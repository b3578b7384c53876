#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, address+undefined sanitizers) into
# ${FUZZ_BUILD_DIR:-build-fuzz} and runs each for a fixed budget:
#   ./scripts/fuzz.sh [SECONDS_PER_TARGET (default 60)] [TARGET ...]
# Each target starts from fuzz/corpus/<target> plus what earlier runs found
# (kept in the build folder). A crash, a sanitizer report, a leak, a timeout
# (10 s per input) or an out-of-memory (2 GB) fails the run; the input is left in
# <build>/artifacts/<target>/ — copy it to tests/fuzz-regressions/<target>/ with
# the fix, where the CTest test fuzz.replay_<target> replays it on every build.
# Prints one line per target: executions, corpus size, findings.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
budget="${1:-60}"
shift || true
targets=("$@")
if ((${#targets[@]} == 0)); then
  targets=(curve_csv image_loader study_json import_table run_cache design_csv)
fi
"$root/scripts/install-deps.sh" fuzz
CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPETIOLAB_FUZZ=ON \
  -DPETIOLAB_SANITIZE=address,undefined -DPETIOLAB_BUILD_GUI=OFF -DPETIOLAB_BUILD_TESTS=OFF \
  -DPETIOLAB_BUILD_BENCH=OFF >/dev/null
names=()
for t in "${targets[@]}"; do names+=("petiolab_fuzz_$t"); done
cmake --build "$build" --parallel "$(nproc)" --target "${names[@]}" >/dev/null
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  cp -n "$root/fuzz/corpus/$t/"* "$corpus/" 2>/dev/null || true
  log="$build/fuzz-$t.log"
  marker="$build/.fuzz-start-$t"
  touch "$marker"
  set +e
  "$build/fuzz/petiolab_fuzz_$t" -max_total_time="$budget" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}' | tail -1)
  crashes=$(find "$artifacts" -type f -newer "$marker" | wc -l)  # this run's findings only
  size=$(find "$corpus" -type f | wc -l)
  echo "fuzz $t: ${execs:-0} executions in ${budget} s, corpus $size inputs, findings $crashes, exit $rc"
  if ((rc != 0 || crashes > 0)); then
    failed=1
    grep -E 'ERROR|SUMMARY|runtime error|Test unit written' "$log" | head -5 >&2
  fi
done
exit $failed
