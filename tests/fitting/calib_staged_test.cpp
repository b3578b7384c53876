// The staged calibration (StagedCalibration.h) on an analytic brittle stand-in
// whose answer is worked out by hand: a bending and a torsion test, each linear
// up to its peak, then falling to a fifth:
//   bending  slope k_b = 2e-7 S_n (N/m),        peak P_b = 4e-5 sigma_n (N)
//   torsion  slope k_q = 3e-12 S_t (N m/rad),    peak T   = 2e-8 tau (N m)
// Measured (the generating values S_n = 2e9, S_t = 3e9, sigma_n = 1.5e5,
// tau = 1e5): k_b = 0.4 N/mm, P_b = 6 N, k_q = 9 N mm/rad, T = 2 N mm. The
// stiffnesses set only the slopes and the strengths only the peaks (not their
// position, which is peak / slope), so stage 1 must recover S_n and S_t from
// the slopes with runs that stop short of the peaks, and stage 2 the strengths
// with the stiffnesses held; the start is off by x1.3 and x0.7, and in a second
// case by x3, outside the screening range, which the steepest path must leave
// (and with torsion's strength 3x too high no bond breaks at the start: the
// probe must move it to where one would, from the bond stress it reports).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "fitting/calibration/LabFeatureSimulator.h"
#include "fitting/calibration/StagedCalibration.h"

using namespace petiolab;
using namespace petiolab::fitting;

namespace {

class BrittleStandIn : public Simulator {
public:
    SimulationResult run(const SimulationRequest& q, Feedback&) override {
        const bool torsion = q.protocol.kind == TestKind::Torsion;
        const double k = torsion ? 3e-12 * q.parameters.get("bond_shear_stiffness_N_per_m3")
                                 : 2e-7 * q.parameters.get("bond_normal_stiffness_N_per_m3");
        const double peak = torsion ? 2e-8 * q.parameters.get("bond_shear_strength_Pa")
                                    : 4e-5 * q.parameters.get("bond_normal_strength_Pa");
        const double xPeak = peak / k, xEnd = q.protocol.endDisplacement;
        if (xEnd < xPeak) ++shortRuns;
        SimulationResult r;
        r.curve.xAxis = torsion ? Axis{"angle", Dimension::Angle, "°"} : Axis{"deflection", Dimension::Length, "mm"};
        r.curve.yAxis = torsion ? Axis{"torque", Dimension::Torque, "N·mm"} : Axis{"force", Dimension::Force, "N"};
        for (int i = 0; i <= 600; ++i) {
            const double x = xEnd * i / 600.0;
            r.curve.x.push_back(x);
            r.curve.y.push_back(x <= xPeak ? k * x : 0.2 * peak);
        }
        r.features["broken_bond_fraction"] = xEnd > xPeak ? 0.1 : 0.0;
        // The most loaded bond carries the strength at the peak, in proportion before it.
        const double atEnd = std::min(xEnd, xPeak) / xPeak;
        if (torsion) r.diagnostics[SimulationKey::BondShearStressMax_Pa] = atEnd * q.parameters.get("bond_shear_strength_Pa");
        else r.diagnostics[SimulationKey::BondNormalStressMax_Pa] = atEnd * q.parameters.get("bond_normal_strength_Pa");
        return r;
    }
    std::string version() const override { return "brittle stand-in 1"; }
    std::atomic<int> shortRuns{0};
};

CalibrationTarget target(TestKind kind, const std::string& feature, double measured, double end, double linearEnd) {
    CalibrationTarget t;
    t.test = toString(kind);
    t.feature = feature;
    t.measured = measured;
    t.request.protocol.kind = kind;
    t.request.protocol.endDisplacement = end;
    t.linearEnd = linearEnd;
    return t;
}

StagedCalibrationParams params(double stiffnessOff, double strengthOff) {
    StagedCalibrationParams p;
    // Peaks at 15 mm and 0.222 rad; runs to 1.25x that; the lab's linear
    // windows end at 60 % of the peak.
    p.targets = {target(TestKind::Bending, "slope_N_per_mm", 0.4, 18.75e-3, 9e-3),
                 target(TestKind::Bending, "peak_force_N", 6.0, 18.75e-3, 9e-3),
                 target(TestKind::Torsion, "slope_Nmm_per_rad", 9.0, 0.2778, 0.1333),
                 target(TestKind::Torsion, "peak_torque_Nmm", 2.0, 0.2778, 0.1333)};
    p.start.values = {{"bond_normal_stiffness_N_per_m3", 2e9 * stiffnessOff},
                      {"bond_shear_stiffness_N_per_m3", 3e9 / stiffnessOff},
                      {"bond_normal_strength_Pa", 1.5e5 / strengthOff},
                      {"bond_shear_strength_Pa", 1e5 * strengthOff}};
    auto around = [&](const char* name) {
        const double v = p.start.get(name);
        return CalibrationFactor{name, v / 1.5, v * 1.5, true};
    };
    p.stiffnessFactors = {around("bond_normal_stiffness_N_per_m3"), around("bond_shear_stiffness_N_per_m3")};
    p.strengthFactors = {around("bond_normal_strength_Pa"), around("bond_shear_strength_Pa")};
    p.engine.ccdCenterPoints = 1;
    p.normalStrength = "bond_normal_strength_Pa";
    p.shearStrength = "bond_shear_strength_Pa";
    return p;
}

void expectRecovered(const StagedCalibrationResult& r) {
    ASSERT_EQ(r.stageNames, (std::vector<std::string>{"stiffness", "strength"}));
    EXPECT_NEAR(r.optimum.get("bond_normal_stiffness_N_per_m3") / 2e9, 1.0, 0.01);
    EXPECT_NEAR(r.optimum.get("bond_shear_stiffness_N_per_m3") / 3e9, 1.0, 0.01);
    EXPECT_NEAR(r.optimum.get("bond_normal_strength_Pa") / 1.5e5, 1.0, 0.01);
    EXPECT_NEAR(r.optimum.get("bond_shear_strength_Pa") / 1e5, 1.0, 0.01);
    for (const auto& [id, e] : r.confirmedErrorPercent) EXPECT_LT(e, 1.0) << id;
    // Stage 1 calibrated only the slopes, stage 2 held the stiffnesses.
    EXPECT_EQ(r.stages[0].confirmed.size(), 2u);
    EXPECT_DOUBLE_EQ(r.stages[1].optimum.get("bond_normal_stiffness_N_per_m3"),
                     r.stages[0].optimum.get("bond_normal_stiffness_N_per_m3"));
}

}  // namespace

TEST(CalibStaged, StiffnessFromTheSlopesWithShortRunsThenStrengthsFromThePeaks) {
    BrittleStandIn dem;
    LabFeatureSimulator sim(dem);
    RunPool pool(sim, {2, 2, std::nullopt});
    NullFeedback fb;
    const StagedCalibrationResult r = calibrateStaged(pool, params(1.3, 0.7), fb);
    expectRecovered(r);
    // Every stiffness-stage run stopped at 1.5x the linear end, before its peak.
    EXPECT_GT(dem.shortRuns.load(), 0);
    const auto e = elasticTargets(params(1.3, 0.7).targets, 1.5);
    ASSERT_EQ(e.size(), 2u);
    EXPECT_NEAR(e[0].request.protocol.endDisplacement, 1.5 * 9e-3, 1e-12);
    EXPECT_NEAR(e[1].request.protocol.endDisplacement, 1.5 * 0.1333, 1e-12);
}

TEST(CalibStaged, TheSteepestPathLeavesTheScreeningRangeWhenTheStartIsFarOff) {
    BrittleStandIn dem;
    LabFeatureSimulator sim(dem);
    RunPool pool(sim, {2, 2, std::nullopt});
    NullFeedback fb;
    const StagedCalibrationResult r = calibrateStaged(pool, params(3.0, 3.0), fb);
    expectRecovered(r);
    for (const auto& stage : r.stages) {
        EXPECT_TRUE(stage.steepest.analysis.at("best_step_outside_screening_range").get<bool>());
        EXPECT_GT(stage.steepest.analysis.at("best_step").get<int>(), 2);
    }
}
