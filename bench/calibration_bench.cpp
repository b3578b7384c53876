// Wall time and run count of the whole calibration path (`petiolab calibrate`
// with its defaults: joint targets, ranges from the data, leave one test kind
// out) on a three-test study, at the coarse preset, and at the default preset
// when asked (`calibration_bench default`); then the same again to show the
// cache's effect: the re-run should do no simulation at all.
//   calibration_bench [coarse|default|fine] [truth|sample]
// "truth" (default): a continuum-truth study (petiolab truth-study: r = 3 mm,
// E = 3.4 MPa, tension, bending and torsion), with each target's error against
// the truth's nominal features; "sample": the bundled sample study.
// Targets of issue 12 on the 2-core machine: < 3 min coarse, < 15 min default.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "app/workflow/calibration/CalibrationWorkflow.h"
#include "app/workflow/sample/ContinuumTruthStudy.h"
#include "app/workflow/sample/SampleStudyGenerator.h"
#include "core/StudyIO.h"
#include "sim/DemSimulator.h"
#include "sim/ModelParameters.h"

using namespace petiolab;

int main(int argc, char** argv) {
    const std::string preset = argc > 1 ? argv[1] : "coarse";
    const std::string which = argc > 2 ? argv[2] : "truth";
    const auto folder = std::filesystem::temp_directory_path() / ("petiolab_calibration_bench_" + which + "_" + preset);
    std::filesystem::remove_all(folder);
    NullFeedback fb;
    app::ContinuumTruthParameters truth;
    if (which == "sample") {
        app::SampleStudyGenerator generator{app::SampleStudyParameters{}};
        app::SampleStudy sample = generator.generate(fb);
        app::SampleStudyGenerator::write(sample, folder, fb);
    } else {
        app::ContinuumTruthStudy study = app::generateContinuumTruthStudy(truth, fb);
        app::writeContinuumTruthStudy(study, truth, folder);
    }
    const Study study = loadStudy(folder, true);

    app::CalibrationWorkflowOptions w;
    w.base = sim::loadPreset("study-calibrated");
    w.preset = preset;
    sim::DemSimulator simulator;
    fitting::SimulatorFactory factory = [] { return std::make_unique<sim::DemSimulator>(); };
    // Other work on the machine slows every figure: say how loaded it was.
    std::ifstream loadavg("/proc/loadavg");
    std::string load1;
    loadavg >> load1;
    std::cout << "study " << which << ", load average (1 min) at start: " << (load1.empty() ? "unknown" : load1)
              << ", " << std::thread::hardware_concurrency() << " cores\n";
    const double targetSeconds = preset == "coarse" ? 180.0 : preset == "default" ? 900.0 : 0.0;
    for (int pass = 1; pass <= 2; ++pass) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = app::runCalibration(study, simulator, factory, w, fb);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cout << "preset " << preset << ", pass " << pass << ": " << s << " s wall, " << r.runs.simulated
                  << " simulated, " << r.runs.cached << " cached, " << r.runs.identical << " identical of "
                  << r.runs.requested << " runs\n";
        if (pass == 1 && targetSeconds > 0)
            std::cout << "  target < " << targetSeconds << " s: " << (s < targetSeconds ? "MET" : "NOT MET") << "\n";
        if (pass == 1 && which != "sample") {
            // Each target against the truth's noiseless nominal feature (not the
            // noisy measured mean the calibration saw).
            const auto& c = r.main.result;
            for (const auto& t : r.main.targets) {
                const auto nominal = app::continuumTruthFeatures(truth, t.request.protocol.kind);
                const auto it = nominal.find(t.feature);
                const auto sim = c.confirmed.find(t.id());
                if (it == nominal.end() || sim == c.confirmed.end()) continue;
                std::cout << "  " << t.id() << ": truth " << it->second << ", calibrated " << sim->second << ", "
                          << 100.0 * (sim->second / it->second - 1.0) << " %\n";
            }
        }
        if (pass == 2)
            std::cout << "  re-run from the cache: " << (r.runs.simulated == 0 ? "no new simulation" : "SIMULATED AGAIN")
                      << "\n"
                      << r.summary;
    }
    std::filesystem::remove_all(folder);
    return 0;
}
