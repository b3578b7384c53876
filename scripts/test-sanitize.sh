#!/usr/bin/env bash
# The whole CTest suite built with AddressSanitizer and UndefinedBehaviorSanitizer
# in ${SANITIZE_BUILD_DIR:-build-sanitize}; extra arguments go to ctest.
# Any report fails the test that produced it (-fno-sanitize-recover=all, and
# ASan/LSan/UBSan halt with an error exit). Known false leaks inside system
# libraries we do not own (glibc's dlerror buffer) are suppressed by name in
# tests/sanitizer/lsan.supp, each with its reason; none of ours are.
#
# Why this build, measured on a DEM bending test of 1.5 s in the normal build
# (README, "Continuous checks"):
# - clang 14 (as for the fuzzers), -O2 -g1: GCC at -O1 ran the DEM about 20x
#   slower, and took twice as long to compile.
# - Three UBSan checks are off. Each instruments every Eigen reference, so
#   Eigen's small-vector code is no longer inlined: 93 s with them, 21 s without.
#   null and object-size are covered by ASan (a null dereference faults and is
#   reported; ASan's shadow memory bounds every access, object-size only those
#   whose size is known at compile time). alignment is not: a misaligned load
#   on x86-64 works, and the suite would not fit in CI with it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SANITIZE_BUILD_DIR:-$root/build-sanitize}"
"$root/scripts/install-deps.sh" fuzz
CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -g1 -DNDEBUG" \
  -DPETIOLAB_SANITIZE=address,undefined -DPETIOLAB_SANITIZE_OFF=alignment,null,object-size \
  -DPETIOLAB_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --parallel "$(nproc)"
export QT_QPA_PLATFORM=offscreen
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# The solver's OpenMP threads spin less on a busy machine (README).
export OMP_WAIT_POLICY=passive
cd "$build"
ctest --output-on-failure --parallel "$(nproc)" --timeout 1800 "$@"
