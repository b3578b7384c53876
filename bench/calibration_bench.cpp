// Wall time of the whole calibration path (`petiolab calibrate` on the
// bundled sample study) at the coarse preset, and at the default preset when
// asked (`calibration_bench default`), then the same again to show the
// cache's effect: the re-run should do no simulation at all.
// Targets of issue 6 on the 2-core machine: < 2 min coarse, < 10 min default.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "app/workflow/calibration/CalibrationWorkflow.h"
#include "app/workflow/sample/SampleStudyGenerator.h"
#include "core/StudyIO.h"
#include "sim/DemSimulator.h"
#include "sim/ModelParameters.h"

using namespace petiolab;

int main(int argc, char** argv) {
    const std::string preset = argc > 1 ? argv[1] : "coarse";
    const auto folder = std::filesystem::temp_directory_path() / ("petiolab_calibration_bench_" + preset);
    std::filesystem::remove_all(folder);
    NullFeedback fb;
    app::SampleStudyGenerator generator{app::SampleStudyParameters{}};
    app::SampleStudy sample = generator.generate(fb);
    app::SampleStudyGenerator::write(sample, folder, fb);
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
    std::cout << "load average (1 min) at start: " << (load1.empty() ? "unknown" : load1) << ", "
              << std::thread::hardware_concurrency() << " cores\n";
    const double targetSeconds = preset == "coarse" ? 120.0 : preset == "default" ? 600.0 : 0.0;
    for (int pass = 1; pass <= 2; ++pass) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = app::runCalibration(study, simulator, factory, w, fb);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cout << "preset " << preset << ", pass " << pass << ": " << s << " s wall, " << r.runs.simulated
                  << " simulated, " << r.runs.cached << " cached of " << r.runs.requested << " runs\n";
        if (pass == 1 && targetSeconds > 0)
            std::cout << "  target < " << targetSeconds << " s: " << (s < targetSeconds ? "MET" : "NOT MET") << "\n";
        if (pass == 2)
            std::cout << "  re-run from the cache: " << (r.runs.simulated == 0 ? "no new simulation" : "SIMULATED AGAIN")
                      << "\n"
                      << r.summary;
    }
    std::filesystem::remove_all(folder);
    return 0;
}
