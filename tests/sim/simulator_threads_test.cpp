// One sim::DemSimulator shared by worker threads (the calibration pool and the
// GUI's job thread do this): concurrent runs must each give exactly the result
// the same request gives when run alone, and lastReport() must hand out a whole
// report of one of them. The reference is the sequential run itself (the solver
// is deterministic for a given seed and thread count, tests/sim/virtual_test_test).
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "core/Feedback.h"
#include "sim/DemSimulator.h"

using namespace petiolab;
using namespace petiolab::sim;

namespace {

SimulationRequest request(double length_m, std::uint64_t seed) {
    SimulationRequest r;
    r.parameters = ModelParameters{}.toParameterSet("study");
    r.specimen.length_m = length_m;
    r.specimen.radius_m = 2e-3;
    r.protocol.kind = TestKind::Bending;
    r.protocol.span_m = 0.8 * length_m;
    r.protocol.endDisplacement = 0.2e-3;
    r.preset = "coarse";
    r.seed = seed;
    return r;
}

}  // namespace

TEST(DemSimulatorThreads, SharedInstanceGivesEachRequestItsOwnResult) {
    DemRunSettings defaults;
    defaults.packing = "random";  // seed-dependent specimens, so a mix-up would show
    defaults.curvePoints = 60;
    DemSimulator shared(defaults);
    const std::vector<SimulationRequest> reqs = {request(14e-3, 1), request(16e-3, 2), request(18e-3, 3),
                                                 request(20e-3, 4)};
    std::vector<SimulationResult> alone;
    for (const auto& r : reqs) {
        NullFeedback fb;
        alone.push_back(shared.run(r, fb));
    }
    std::vector<SimulationResult> together(reqs.size());
    std::vector<std::thread> workers;
    for (std::size_t k = 0; k < reqs.size(); ++k)
        workers.emplace_back([&, k] {
            NullFeedback fb;
            together[k] = shared.run(reqs[k], fb);
        });
    for (auto& t : workers) t.join();
    for (std::size_t k = 0; k < reqs.size(); ++k) {
        ASSERT_EQ(alone[k].curve.y.size(), together[k].curve.y.size()) << "request " << k;
        EXPECT_EQ(alone[k].curve.y, together[k].curve.y) << "request " << k;
        EXPECT_EQ(alone[k].diagnostics.at("particles"), together[k].diagnostics.at("particles"));
    }
    // The kept report is one of the four, whole: its counts match one request's result.
    const DemRunReport last = shared.lastReport();
    int matches = 0;
    for (const auto& r : together)
        matches += last.info.particles == r.diagnostics.at("particles") && last.test.curve.y == r.curve.y;
    EXPECT_EQ(matches, 1);
}
