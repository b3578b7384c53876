// The strength stage of the calibration (DESIGN.md: the study's strengths never
// break a bond, so the calibration must fit them). An analytic brittle-beam
// stand-in, hand-worked:
//   unbroken force  F(x) = c S d^4 x          (S normal stiffness, d disk scale)
//   bond stress     sigma(x) = e S x          (largest intact bond)
//   the first bond breaks at x_b = sigma_n / (e S); the curve peaks there and
//   falls to half, so peak P = c d^4 sigma_n / e at x_b.
// Measured: P* = 6 N at x* = 4 mm. The stiffness stage runs to x* and fits the
// unbroken F(x*) = 6 N, i.e. S d^4 = 6 / (c x*); nothing breaks (sigma_n =
// 1e11 Pa). The strength stage must then find, with d held at the stiffness
// optimum: S = S_1 (the same S d^4) and sigma_n = e S_1 x*, the largest bond
// stress of the confirmation run (fraction 1.0 of it). The stand-in's shear
// strength has no effect, so it is not identified (its value is not checked).
// The quadratic surfaces approximate x_b ~ 1/S over the design, so the
// confirmation lands within a few per cent, not exactly (measured: S d^4 at
// 0.98, sigma_n at 1.02 of the answer; errors 0.2 % and 1.6 %): 5 % is asserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fitting/calibration/Calibration.h"
#include "fitting/calibration/LabFeatureSimulator.h"

using namespace petiolab;
using namespace petiolab::fitting;

namespace {

constexpr double kC = 1.3653e-7;  // N/m per (N/m^3): F(x) = kC S d^4 x
constexpr double kE = 1.0e-2;     // Pa per (N/m^3 x m): sigma = kE S x

class BrittleBeam : public Simulator {
public:
    SimulationResult run(const SimulationRequest& q, Feedback&) override {
        const double S = q.parameters.get("bond_normal_stiffness_N_per_m3");
        const double d = q.parameters.get("bond_disk_scale");
        const double sn = q.parameters.get("bond_normal_strength_Pa");
        (void)q.parameters.get("bond_shear_strength_Pa");
        const double xEnd = q.protocol.endDisplacement;
        const double xb = sn / (kE * S);
        SimulationResult r;
        r.curve.xAxis = {"deflection", Dimension::Length, "mm"};
        r.curve.yAxis = {"force", Dimension::Force, "N"};
        for (int i = 0; i <= 400; ++i) {
            const double x = xEnd * i / 400.0;
            const double up = kC * S * std::pow(d, 4) * std::min(x, xb);
            r.curve.x.push_back(x);
            r.curve.y.push_back(x <= xb ? up : 0.5 * up);
        }
        r.features["broken_bond_fraction"] = xEnd > xb ? 0.2 : 0.0;
        r.diagnostics["bond_normal_stress_max_Pa"] = kE * S * std::min(xEnd, xb);
        r.diagnostics["bond_shear_stress_max_Pa"] = 0.5 * kE * S * std::min(xEnd, xb);
        return r;
    }
    std::string version() const override { return "brittle-beam 1"; }
};

CalibrationTarget bendingTarget(const std::string& feature, double measured) {
    CalibrationTarget t;
    t.test = "bending";
    t.feature = feature;
    t.measured = measured;
    t.request.protocol.kind = TestKind::Bending;
    t.request.protocol.endDisplacement = 4e-3;  // to the measured peak
    return t;
}

CalibrationParams params() {
    CalibrationParams p;
    p.factors = {{"bond_normal_stiffness_N_per_m3", 1e9, 5e9}, {"bond_disk_scale", 1.0, 1.5}};
    p.targets = {bendingTarget("peak_force_N", 6.0)};
    p.strengthTargets = {bendingTarget("displacement_at_peak_mm", 4.0)};
    p.base.values = {{"bond_normal_stiffness_N_per_m3", 3e9},
                     {"bond_disk_scale", 1.25},
                     {"bond_normal_strength_Pa", 1e11},
                     {"bond_shear_strength_Pa", 5e10}};
    p.ccdCenterPoints = 3;
    return p;
}

}  // namespace

TEST(CalibStrength, FitsTheStrengthThatPutsThePeakWhereItWasMeasured) {
    BrittleBeam beam;
    LabFeatureSimulator sim(beam);
    RunPool pool(sim, {1, 1, std::nullopt});
    NullFeedback fb;
    const CalibrationResult r = calibrate(pool, params(), fb);

    // Stage 1 broke nothing and hit the unbroken F(x*) = 6 N.
    ASSERT_FALSE(r.confirmation.runs.empty());
    EXPECT_NEAR(r.confirmation.runs.front().values.at("bending.peak_force_N"), 6.0, 0.06);
    ASSERT_TRUE(r.strengthsFitted);
    EXPECT_EQ(r.strength.runs.size(), 8u + 6u + 3u);  // 2^3 + 2x3 axial + 3 centre

    // The hand-worked answer: S d^4 unchanged, sigma_n = e S x*.
    const double d = r.optimum.get("bond_disk_scale");
    const double S = r.optimum.get("bond_normal_stiffness_N_per_m3");
    const double S1d4 = 6.0 / (kC * 4e-3);
    EXPECT_NEAR(S * std::pow(d, 4) / S1d4, 1.0, 0.05);
    EXPECT_NEAR(r.optimum.get("bond_normal_strength_Pa") / (kE * S * 4e-3), 1.0, 0.05);
    // The confirmation breaks bonds and meets both targets within 5 %.
    EXPECT_LT(r.confirmedErrorPercent.at("bending.peak_force_N"), 5.0);
    EXPECT_LT(r.confirmedErrorPercent.at("bending.displacement_at_peak_mm"), 5.0);
    EXPECT_TRUE(r.warnings.empty() || std::none_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
        return w.find("no bond broke") != std::string::npos;
    }));
}

TEST(CalibStrength, WithoutStrengthTargetsTheGapIsOnlyFlagged) {
    BrittleBeam beam;
    LabFeatureSimulator sim(beam);
    RunPool pool(sim, {1, 1, std::nullopt});
    NullFeedback fb;
    CalibrationParams p = params();
    p.strengthTargets.clear();
    const CalibrationResult r = calibrate(pool, p, fb);
    EXPECT_FALSE(r.strengthsFitted);
    EXPECT_DOUBLE_EQ(r.optimum.get("bond_normal_strength_Pa"), 1e11);
    EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(),
                            [](const std::string& w) { return w.find("no bond broke") != std::string::npos; }));
}
