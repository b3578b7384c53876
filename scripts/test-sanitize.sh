#!/usr/bin/env bash
# The whole CTest suite built with AddressSanitizer and UndefinedBehaviorSanitizer
# (GCC, the compiler of the normal build) in ${SANITIZE_BUILD_DIR:-build-sanitize}.
# Any report fails the test that produced it (-fno-sanitize-recover=all, and
# ASan/LSan/UBSan halt with an error exit). Leaks inside system libraries we
# do not own (fontconfig, Qt's platform plugins) are suppressed by name in
# tests/sanitizer/lsan.supp; none of ours are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SANITIZE_BUILD_DIR:-$root/build-sanitize}"
"$root/scripts/install-deps.sh"
# -O1 keeps the sanitized build and its run times reasonable on two cores;
# benchmarks are not part of the suite.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1 -DNDEBUG" \
  -DPETIOLAB_SANITIZE=address,undefined -DPETIOLAB_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --parallel "$(nproc)"
export QT_QPA_PLATFORM=offscreen
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# The solver's OpenMP threads spin less on a busy machine (README).
export OMP_WAIT_POLICY=passive
cd "$build"
# Not the accuracy label: its calibrations of continuum-truth studies (minutes
# each at full speed) run the calibration code the other labels already cover,
# and the DEM's ~20x slow-down under the sanitizers would take them past any
# timeout.
ctest --output-on-failure --parallel "$(nproc)" --timeout 1800 --label-exclude accuracy
