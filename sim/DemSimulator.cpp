#include "sim/DemSimulator.h"

namespace petiolab::sim {

SimulationResult DemSimulator::run(const SimulationRequest& request, Feedback& feedback) {
    DemRunSettings s = defaults_;
    s.preset = request.preset.empty() ? s.preset : request.preset;
    s.seed = request.seed;
    s.threads = request.threads;
    DemRunReport report = runDemTest(request.parameters, request.specimen, request.protocol, s, feedback);
    SimulationResult out;
    out.curve = report.test.curve;
    out.features = report.test.features;
    out.diagnostics = report.diagnostics;
    out.warnings = report.test.warnings;
    for (auto& w : out.warnings) feedback.warning(w);
    {
        const std::lock_guard<std::mutex> lock(lastMutex_);
        last_ = std::move(report);
    }
    return out;
}

DemRunReport DemSimulator::lastReport() const {
    const std::lock_guard<std::mutex> lock(lastMutex_);
    return last_;
}

}  // namespace petiolab::sim
