// Replicates supply the pure error of the response-surface ANOVA only if the
// simulator's result depends on the seed. A noise-free stand-in (a lattice
// packing behaves so) must be reported, not silently give a zero pure error;
// with seeded noise no such warning is given.
#include <gtest/gtest.h>

#include <algorithm>

#include "CalibStandIn.h"
#include "fitting/calibration/Calibration.h"

using namespace petiolab;
using namespace petiolab::fitting;

namespace {

bool warnsOfIdenticalReplicates(double noiseSd) {
    calibtest::StandInSimulator sim(noiseSd);
    RunPool pool(sim, {1, 1, std::nullopt});
    CalibrationParams p;
    p.factors = calibtest::factors();
    p.targets = {calibtest::target("bending", 11.0)};
    p.base = calibtest::baseParameters();
    p.replicates = 2;
    NullFeedback fb;
    const CalibrationResult r = calibrate(pool, p, fb);
    return std::any_of(r.warnings.begin(), r.warnings.end(),
                       [](const std::string& w) { return w.find("replicates gave identical") != std::string::npos; });
}

}  // namespace

TEST(CalibReplicates, SeedIndependentSimulatorIsReported) {
    EXPECT_TRUE(warnsOfIdenticalReplicates(0.0));
    EXPECT_FALSE(warnsOfIdenticalReplicates(0.05));
}
