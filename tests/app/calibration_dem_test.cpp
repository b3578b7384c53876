// One small real-DEM calibration at the coarse preset (issue 6): the bending
// peak of a short bonded cylinder simulated at known bond stiffnesses is the
// "measurement"; the calibration path (screening -> steepest -> CCD ->
// optimum -> confirmation) through the embedded solver must find a parameter
// set that reproduces it, and recover the normal stiffness that generated it
// (the bending peak is governed by S_n; S_t moves it far less). The reference
// is the generating parameter set itself, not a value of the code under test.
#include <gtest/gtest.h>

#include <cmath>

#include "fitting/calibration/Calibration.h"
#include "fitting/calibration/LabFeatureSimulator.h"
#include "sim/DemSimulator.h"
#include "sim/ModelParameters.h"

using namespace petiolab;
using namespace petiolab::fitting;

namespace {

// A fixed speed-up instead of the preset's natural periods: one loading time
// for every run keeps the test to about 30 runs x 0.2 s, and this 30 mm bar's
// lowest bending mode is fast enough for it to stay quasi-static (the runs'
// own check would warn otherwise; a fixed speed-up is never rerun).
sim::DemRunSettings fastSettings() {
    sim::DemRunSettings s;
    s.speedup = 60.0;
    return s;
}

SimulationRequest smallBending() {
    SimulationRequest q;
    q.specimen.length_m = 0.030;
    q.specimen.radius_m = 2.5e-3;
    q.protocol.kind = TestKind::Bending;
    q.protocol.span_m = 0.024;
    q.protocol.endDisplacement = 2e-3;
    q.preset = "coarse";
    return q;
}

}  // namespace

TEST(CalibrationDem, CoarseBendingCalibrationRecoversTheGeneratingStiffness) {
    const ParameterSet base = sim::loadPreset("study-calibrated");
    sim::DemSimulator dem(fastSettings());
    LabFeatureSimulator simulator(dem);
    NullFeedback fb;

    SimulationRequest truth = smallBending();
    truth.parameters = base;
    truth.parameters.values["bond_normal_stiffness_N_per_m3"] = 4.2e9;  // off the range centre (3e9)
    truth.parameters.values["bond_shear_stiffness_N_per_m3"] = 4.0e9;
    const SimulationResult measured = simulator.run(truth, fb);
    const double peak = measured.features.at("peak_force_N");
    ASSERT_GT(peak, 0.0);
    for (const auto& w : measured.warnings) EXPECT_EQ(w.find("not quasi-static"), std::string::npos) << w;

    CalibrationParams p;
    p.factors = {{"bond_normal_stiffness_N_per_m3", 1.0e9, 5.0e9}, {"bond_shear_stiffness_N_per_m3", 2.5e9, 7.5e9}};
    CalibrationTarget t;
    t.test = "bending";
    t.feature = "peak_force_N";
    t.measured = peak;
    t.request = smallBending();
    p.targets = {t};
    p.base = base;
    p.preset = "coarse";
    p.ccdCenterPoints = 3;
    RunPool pool(simulator, {2, 2, std::nullopt}, [] {
        return std::make_unique<LabFeatureSimulator>(std::make_unique<sim::DemSimulator>(fastSettings()));
    });
    const CalibrationResult r = calibrate(pool, p, fb);

    EXPECT_LT(r.confirmedErrorPercent.at("bending.peak_force_N"), 2.0);
    EXPECT_NEAR(r.optimum.get("bond_normal_stiffness_N_per_m3") / 4.2e9, 1.0, 0.10);
    EXPECT_EQ(r.significant.front(), "bond_normal_stiffness_N_per_m3");
}
