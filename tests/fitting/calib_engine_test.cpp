// The calibration path on an analytic stand-in (CalibStandIn.h) whose answer
// is worked out by hand below; every expected number comes from that
// hand calculation, not from the code under test.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/Error.h"

#include "CalibStandIn.h"
#include "fitting/calibration/Calibration.h"
#include "fitting/calibration/Validation.h"

using namespace petiolab;
using namespace petiolab::fitting;

namespace {

CalibrationParams singleTarget() {
    CalibrationParams p;
    p.factors = calibtest::factors();
    p.targets = {calibtest::target("bending", 11.0)};
    p.base = calibtest::baseParameters();
    p.seed = 7;
    return p;
}

const nlohmann::json& anovaRow(const nlohmann::json& anova, const std::string& source) {
    for (const auto& r : anova)
        if (r.at("source") == source) return r;
    throw std::runtime_error("no ANOVA row " + source);
}

}  // namespace

// Hand calculation (bending y = 10 + 2 u1 + u2, target 11):
// screening finds p1 and p2 (effects 4 and 2), not p3, p4 (0).
// Steepest path: the error gradient at the centre is proportional to -(2, 1),
// so each step is (0.5, 0.25) coded; step 1 gives y = 11.25 (2.27 %), step 0
// 10 (9.09 %), step 2 12.5 (13.6 %): best step 1, CCD centre p1 = 2.5,
// p2 = 22.5, half-ranges 0.5 and 5. In CCD units y = 11.25 + v1 + 0.5 v2; the
// point of the contour y = 11 nearest the centre is v = -0.25 (1, 0.5)/1.25
// = (-0.2, -0.1), i.e. p1 = 2.4, p2 = 22.0; p3, p4 stay at mid (0.3, 150).
TEST(CalibEngine, SingleTargetFindsTheHandWorkedOptimum) {
    calibtest::StandInSimulator sim(0.01);
    RunPool pool(sim, {2, 2, std::nullopt});
    NullFeedback fb;
    const CalibrationResult r = calibrate(pool, singleTarget(), fb);

    EXPECT_EQ(r.significant, (std::vector<std::string>{"p1", "p2"}));
    EXPECT_EQ(r.screening.runs.size(), 12u);
    EXPECT_EQ(r.steepest.analysis.at("best_step").get<int>(), 1);
    ASSERT_EQ(r.ccdCoding.size(), 2u);
    EXPECT_NEAR(r.ccdCoding[0].low, 2.0, 1e-9);   // step of the base factor is exact
    EXPECT_NEAR(r.ccdCoding[0].high, 3.0, 1e-9);
    EXPECT_NEAR(r.ccdCoding[1].centre(), 22.5, 0.05);
    EXPECT_NEAR(r.ccdCoding[1].halfRange(), 5.0, 1e-9);
    // 2^2 factorial + 4 axial + 6 centre = 14 runs (rotatable alpha = sqrt 2).
    EXPECT_EQ(r.ccd.runs.size(), 14u);
    // Pure error from the 6 centre points: 5 df.
    const auto& anova = r.ccd.analysis.at("targets").at("bending.peak_force_N").at("anova");
    EXPECT_EQ(anovaRow(anova, "Pure Error").at("df").get<int>(), 5);

    EXPECT_NEAR(r.optimum.get("p1"), 2.4, 0.02);
    EXPECT_NEAR(r.optimum.get("p2"), 22.0, 0.2);
    EXPECT_DOUBLE_EQ(r.optimum.get("p3"), 0.3);
    EXPECT_DOUBLE_EQ(r.optimum.get("p4"), 150.0);
    // Confirmation: within a few noise SDs (0.01 N on 11 N) of the target.
    EXPECT_LT(r.confirmedErrorPercent.at("bending.peak_force_N"), 0.4);
    // Every solution the optimiser reports meets the target on the surface.
    for (const auto& s : r.solutions.solutions) EXPECT_NEAR(s.predicted, 11.0, 1e-3);
}

// Replicates with distinct seeds supply pure error: the 14 CCD rows run twice
// are 8 distinct non-centre settings with 2 runs each (8 x 1 df) and one
// centre setting with 6 x 2 = 12 runs (11 df): 19 pure-error df.
TEST(CalibEngine, ReplicatesAddPureError) {
    calibtest::StandInSimulator sim(0.01);
    RunPool pool(sim, {2, 2, std::nullopt});
    NullFeedback fb;
    CalibrationParams p = singleTarget();
    p.replicates = 2;
    const CalibrationResult r = calibrate(pool, p, fb);
    EXPECT_EQ(r.ccd.runs.size(), 28u);
    const auto& anova = r.ccd.analysis.at("targets").at("bending.peak_force_N").at("anova");
    EXPECT_EQ(anovaRow(anova, "Pure Error").at("df").get<int>(), 19);
    // Seeds differ between replicates.
    EXPECT_NE(r.ccd.runs[0].seed, r.ccd.runs[1].seed);
    EXPECT_NEAR(r.optimum.get("p1"), 2.4, 0.02);
}

// Joint calibration on bending (target 11) and tension (y = 6 + 0.5 u1 -
// 1.5 u2, target 5.5): both are met only where 2 u1 + u2 = 1 and
// 0.5 u1 - 1.5 u2 = -0.5, i.e. u1 = 2/7, u2 = 3/7: p1 = 2 + 2/7 = 2.2857,
// p2 = 20 + 30/7 = 24.2857 (hand-solved 2x2 system).
TEST(CalibEngine, JointCalibrationMeetsBothTargets) {
    calibtest::StandInSimulator sim(0.005);
    RunPool pool(sim, {2, 2, std::nullopt});
    NullFeedback fb;
    CalibrationParams p = singleTarget();
    p.targets.push_back(calibtest::target("tension", 5.5));
    const CalibrationResult r = calibrate(pool, p, fb);
    EXPECT_EQ(r.steepest.analysis.at("best_step").get<int>(), 1);
    EXPECT_NEAR(r.optimum.get("p1"), 2.0 + 2.0 / 7.0, 0.02);
    EXPECT_NEAR(r.optimum.get("p2"), 20.0 + 30.0 / 7.0, 0.2);
    EXPECT_LT(r.confirmedCombinedErrorPercent, 0.5);
}

// Validation on a held-out test and cross-validation. Calibrated on bending
// alone the contour is a line; its point nearest the CCD centre (p1 = 2.4,
// p2 = 22, above) predicts tension y = 6 + 0.5 (0.4) - 1.5 (0.2) = 5.9, i.e.
// R_f = |5.5 - 5.9| / 5.5 = 7.27 %: one test alone hides that gap.
TEST(CalibEngine, HeldOutValidationShowsTheGapOfASingleTestFit) {
    calibtest::StandInSimulator sim(0.001);
    RunPool pool(sim, {2, 2, std::nullopt});
    NullFeedback fb;
    const CalibrationResult r = calibrate(pool, singleTarget(), fb);
    CalibrationTarget held = calibtest::target("tension", 5.5);
    Curve measured;
    for (int i = 0; i <= 20; ++i) {
        measured.x.push_back(i * 0.5e-4);
        measured.y.push_back(5.5 * i / 20.0);
    }
    held.measuredCurve = measured;
    const ValidationResult v = validate(pool, r.optimum, {held}, "coarse", 1, 3, fb);
    ASSERT_EQ(v.rows.size(), 1u);
    EXPECT_NEAR(v.rows[0].simulated, 5.9, 0.01);
    EXPECT_NEAR(v.rows[0].relativeErrorPercent, 100.0 * 0.4 / 5.5, 0.2);
    // Both curves are straight lines through the origin: R_k = 1.
    ASSERT_TRUE(v.rows[0].rk.has_value());
    EXPECT_NEAR(*v.rows[0].rk, 1.0, 1e-9);

}

TEST(CalibEngine, CombinedErrorAndBadInput) {
    // sqrt((1*10^2 + 3*20^2)/4) = sqrt(325) (hand-computed).
    std::vector<CalibrationTarget> t = {calibtest::target("a", 10.0), calibtest::target("b", 5.0)};
    t[1].weight = 3.0;
    EXPECT_NEAR(combinedErrorPercent(t, {{"a.peak_force_N", 11.0}, {"b.peak_force_N", 4.0}}), std::sqrt(325.0),
                1e-12);
    calibtest::StandInSimulator sim(0.0);
    RunPool pool(sim, {1, 1, std::nullopt});
    NullFeedback fb;
    CalibrationParams p = singleTarget();
    p.targets[0].feature = "no_such_feature";
    EXPECT_THROW(calibrate(pool, p, fb), Error);
    p = singleTarget();
    p.targets[0].measured = 0.0;
    EXPECT_THROW(calibrate(pool, p, fb), Error);
    EXPECT_THROW(parseFactorList("p1:3:1"), Error);
    EXPECT_EQ(parseFactorList("a:1:2,b:3:4").size(), 2u);
}

// The study's Table 3 ranges (DESIGN.md section 1: S_n 1-5e9, S_t 2.5-7.5e9
// N/m^3, strengths 1-2e11 and 0.5-1e11 Pa, R_B/r 1-1.5) reach a solver by its
// parameters' roles, whatever it calls them; a missing role is an error.
TEST(CalibEngine, StudyRangesFindTheirParametersByRole) {
    namespace R = ParameterRole;
    std::vector<ParameterSpec> specs;
    for (const char* role :
         {R::BondShearStrength, R::BondRadiusScale, R::BondNormalStiffness, R::BondShearStiffness, R::BondNormalStrength})
        specs.push_back({std::string("my_") + role, role, "", 0, 0, 0, "", "", 0});
    const std::vector<CalibrationFactor> f = studyBondFactors(specs);
    ASSERT_EQ(f.size(), 5u);
    EXPECT_EQ(f[0].name, "my_bond_normal_stiffness");
    EXPECT_EQ(f[0].low, 1.0e9);
    EXPECT_EQ(f[0].high, 5.0e9);
    EXPECT_EQ(f[1].name, "my_bond_shear_stiffness");
    EXPECT_EQ(f[1].low, 2.5e9);
    EXPECT_EQ(f[3].name, "my_bond_shear_strength");
    EXPECT_EQ(f[3].high, 1.0e11);
    EXPECT_EQ(f[4].name, "my_bond_radius_scale");
    EXPECT_EQ(f[4].high, 1.5);
    specs.pop_back();  // no normal strength
    EXPECT_THROW(studyBondFactors(specs), Error);
}

// A CCD too small to reach the target (half-range 0.05 of the screening's:
// the surface's optimum lies on the design's sphere, about 2 % short of the
// hand-worked y = 11) designs again around it, unless the surfaces' predicted
// error there is already below ccdDoneBelowPercent.
TEST(CalibEngine, AnOptimumOnTheSphereIsDesignedAgainOnlyWhenItsErrorIsWorthIt) {
    calibtest::StandInSimulator sim(0.01);
    RunPool pool(sim, {2, 2, std::nullopt});
    NullFeedback fb;
    CalibrationParams p = singleTarget();
    p.ccdHalfRange = 0.05;
    p.ccdDoneBelowPercent = 0.0;  // every boundary optimum is designed again
    const CalibrationResult again = calibrate(pool, p, fb);
    const auto& r1 = again.ccd.analysis.at("rounds");
    ASSERT_GE(r1.size(), 2u);
    EXPECT_TRUE(r1[0].at("optimum_on_boundary").get<bool>());
    EXPECT_GT(r1[0].at("predicted_error_percent").get<double>(), 0.5);
    EXPECT_GT(again.ccd.runs.size(), 14u);
    p.ccdDoneBelowPercent = 50.0;  // far above that error: one design
    const CalibrationResult once = calibrate(pool, p, fb);
    const auto& r2 = once.ccd.analysis.at("rounds");
    ASSERT_EQ(r2.size(), 1u);
    EXPECT_TRUE(r2[0].at("optimum_on_boundary").get<bool>());
    EXPECT_TRUE(r2[0].contains("not_designed_again"));
    EXPECT_EQ(once.ccd.runs.size(), 14u);
}
