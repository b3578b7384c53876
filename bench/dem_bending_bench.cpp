// Wall time of the default three-point bending test of a 70 mm petiole (radius
// 3.5 mm, span 50 mm, the study's calibrated parameters), per preset. Printed,
// never asserted. Besides the wall time it prints the process CPU time of the run
// (getrusage), which is the fair figure on a machine loaded by other work: for a
// one-thread run CPU time is what the wall time would be on an idle core.
// Usage: dem_bending_bench [threads] [preset[@speedup] ...]  (e.g. coarse@50 to compare speed-ups)
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/Feedback.h"
#include "sim/DemRun.h"
#include "sim/ModelParameters.h"
#include "sim/Parallel.h"

using namespace petiolab;
using namespace petiolab::sim;

namespace {
// The machine's 1-minute load average, printed beside every timing (a timing
// on a loaded machine says little without it).
double loadAverage() {
    double l[1] = {0.0};
    return getloadavg(l, 1) == 1 ? l[0] : -1.0;
}
}  // namespace

int main(int argc, char** argv) {
    const int threads = argc > 1 ? std::max(1, std::atoi(argv[1])) : availableThreads();
    std::vector<std::string> presets;
    for (int i = 2; i < argc; ++i) presets.push_back(argv[i]);
    if (presets.empty()) presets = {"coarse", "default"};
    // The shipped preset, as `petiolab simulate --preset study-calibrated` uses it (it
    // names no local damping, so the resolution preset's applies).
    const ParameterSet params = loadPreset("study-calibrated");
    SpecimenGeometry g;
    g.length_m = 0.070;
    g.radius_m = 3.5e-3;
    SimulationProtocol p;
    p.kind = TestKind::Bending;
    auto cpuSeconds = [] {
        rusage u{};
        getrusage(RUSAGE_SELF, &u);
        return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    };
    for (const auto& name : presets) {
        const double cpu0 = cpuSeconds();
        DemRunSettings s;
        const auto at = name.find('@');
        s.preset = name.substr(0, at);
        if (at != std::string::npos) s.speedup = std::atof(name.c_str() + at + 1);
        s.threads = threads;
        NullFeedback fb;
        const DemRunReport r = runDemTest(params, g, p, s, fb);
        const double cpu = cpuSeconds() - cpu0;
        std::printf("bending %-8s d=%.1f mm  %5d spheres %6d bonds  %6.0f steps  speed-up %6.0f  peak %.3f N  "
                    "quasi-static %s (kinetic/work %.3g, imbalance %.3g)  wall %.2f s  CPU %.2f s  (%d threads)\n",
                    name.c_str(), r.preset.diameter_m * 1e3, r.info.particles, r.info.bonds,
                    r.diagnostics.at("steps"), r.speedup, r.test.features.at("peak_force_N"),
                    r.test.quasiStatic ? "yes" : "no", r.diagnostics.at("kinetic_to_external_work_ratio"),
                    r.diagnostics.at("end_force_imbalance_ratio"), r.wall_s, cpu, threads);
        if (name == "default")
            std::printf("target default bending of a 70 mm petiole under 10 s wall: %s (wall %.2f s, CPU %.2f s, "
                        "load average %.2f)\n", r.wall_s < 10.0 ? "MET" : "NOT MET", r.wall_s, cpu, loadAverage());
    }
    return 0;
}
