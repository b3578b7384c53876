#!/usr/bin/env bash
# Builds and runs the benchmarks (Release) and prints their figures; nothing is
# asserted. Peers for the DEM comparison (LAMMPS, Yade) are used when installed
# from Debian packages (apt-get install lammps yade); absent peers are reported.
# Usage: scripts/bench.sh [--quick]
#        scripts/bench.sh --gap [CASES]   the blind gap benchmark alone (issue 13),
#        resumable: each case is a calibration and a diagnosis at coarse (about
#        20 min on 2 cores), so 30 cases take hours; run it again to go on.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
threads="$(nproc)"
quick="${1:-}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPETIOLAB_BUILD_GUI=OFF >/dev/null
if [ "$quick" = "--gap" ]; then
  cmake --build "$build" --target petiolab --parallel "$threads"
  # The whole catalogue, 3 cases per effect and 6 effect-free for 30 cases.
  (cd "$root" && "$build/bin/petiolab" gap-benchmark --cases "${2:-30}" --seed 1 --preset coarse \
     --out "$build/gap-benchmark-seed1")
  exit 0
fi
# --- DEM (sim/) ---
cmake --build "$build" --target dem_throughput_bench dem_bending_bench calibration_bench diagnosis_bench --parallel "$threads"
# Runs LAMMPS and Yade (scripts/bench_yade_beam.py) itself and prints the ratios.
(cd "$root" && "$build/bench/dem_throughput_bench" "$threads" $quick)
# Bending: one thread (CPU time is the fair figure on a loaded machine), then all;
# coarse@30 is the half-speed reference of the quasi-static check.
(cd "$root" && "$build/bench/dem_bending_bench" 1 coarse coarse@30 default)
(cd "$root" && "$build/bench/dem_bending_bench" "$threads" default)
# --- calibration (issue 6): the whole path on the sample study, then a re-run
# from the cache; the default preset takes minutes, so --quick skips it.
(cd "$root" && "$build/bench/calibration_bench" coarse)
if [ "$quick" != "--quick" ]; then (cd "$root" && "$build/bench/calibration_bench" default); fi
# --- diagnosis (issue 13): calibrate the truth study, then diagnose it, then
# again from the cache; --quick times the diagnosis alone from a preset.
if [ "$quick" = "--quick" ]; then (cd "$root" && "$build/bench/diagnosis_bench" coarse preset);
else (cd "$root" && "$build/bench/diagnosis_bench" coarse calibrate); fi
