// The catalogue's effects in the continuum truth (ContinuumTruthEffect.h)
// against closed forms worked by hand here, and their plumbing into the
// generated study (ContinuumTruthStudy.h).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <opencv2/imgcodecs.hpp>

#include "app/workflow/sample/ContinuumTruthEffect.h"
#include "app/workflow/sample/ContinuumTruthStudy.h"
#include "core/Error.h"

using namespace petiolab;
using namespace petiolab::app;

namespace {

TruthAdjustment adjust(const std::string& name, double m, TestKind kind, TwistDirection dir = TwistDirection::None,
                       double groupPosition = 0.5, double strainRate = 1e-3) {
    TruthTestConditions c;
    c.kind = kind;
    c.direction = dir;
    c.groupPosition = groupPosition;
    c.strainRate_per_s = strainRate;
    c.freeLengthFraction = 50.0 / 70.0;
    c.spanFraction = 50.0 / 70.0;
    return truthAdjustment({name, m}, c);
}

}  // namespace

TEST(ContinuumTruthEffect, EllipticalSectionOfTheSameAreaAsItsCircle) {
    // a/b = 2, a b = r^2: I_minor = pi a b^3 / 4 = (pi r^4 / 4) (b/a), so the
    // bending slope halves; J = pi a^3 b^3 / (a^2 + b^2) against pi r^4 / 2:
    // 2 a b / (a^2 + b^2) = 2 x 2 / 5 = 0.8; both peaks (sigma I / b and
    // tau pi a b^2 / 2) x (b/a)^(1/2) = 0.7071; tension sees only the area.
    EXPECT_NEAR(adjust("section_shape", 2.0, TestKind::Bending).slopeFactor, 0.5, 1e-12);
    EXPECT_NEAR(adjust("section_shape", 2.0, TestKind::Bending).peakFactor, 0.70710678, 1e-8);
    EXPECT_NEAR(adjust("section_shape", 2.0, TestKind::Torsion).slopeFactor, 0.8, 1e-12);
    EXPECT_NEAR(adjust("section_shape", 2.0, TestKind::Torsion).peakFactor, 0.70710678, 1e-8);
    EXPECT_DOUBLE_EQ(adjust("section_shape", 2.0, TestKind::Tension).slopeFactor, 1.0);
    double a = 0, b = 0;
    ellipseSemiAxes(3.0, 2.0, a, b);
    EXPECT_NEAR(a * b, 9.0, 1e-12);
    EXPECT_NEAR(a / b, 2.0, 1e-12);
}

TEST(ContinuumTruthEffect, ShellOverCoreWeighsTheShellByTheFourthPower) {
    // t = 0.15 r, s = 3: phi_A = 1 - 0.85^2 = 0.2775, phi_I = 1 - 0.85^4 =
    // 0.47799375; (1 + 2 phi_I) / (1 + 2 phi_A) = 1.9559875 / 1.555.
    EXPECT_NEAR(adjust("shell_core", 3.0, TestKind::Bending).slopeFactor, 1.9559875 / 1.555, 1e-9);
    EXPECT_NEAR(adjust("shell_core", 3.0, TestKind::Torsion).peakFactor, 1.9559875 / 1.555, 1e-9);
    EXPECT_DOUBLE_EQ(adjust("shell_core", 3.0, TestKind::Tension).slopeFactor, 1.0);
}

TEST(ContinuumTruthEffect, AxialGradientInSeriesAndInBending) {
    // Clamped, g = 0.5 over the free 5/7 of the length: g u0 = 0.357143;
    // the harmonic mean of 1 + g u: 2 g u0 / ln((1 + g u0)/(1 - g u0)).
    const double gu = 0.5 * 50.0 / 70.0;
    EXPECT_NEAR(adjust("axial_gradient", 0.5, TestKind::Tension).slopeFactor, 2 * gu / std::log((1 + gu) / (1 - gu)), 1e-12);
    EXPECT_NEAR(adjust("axial_gradient", 0.5, TestKind::Tension).peakFactor, 1 - gu, 1e-12);
    // Bending: 1/k ~ int (1-|x|)^2 / (1 + c x) dx, c = g S/L, by the series
    // 1/(1 + c x) = sum (-c x)^n: the odd terms vanish, int x^2 (1-|x|)^2 =
    // 1/15, int x^4 (1-|x|)^2 = 2/105, int x^6 (1-|x|)^2 = 1/126, against
    // int (1-|x|)^2 = 2/3. The peak stays at midspan, where E is the mean.
    const double c = gu, c2 = c * c;
    const double series = (2.0 / 3.0) / (2.0 / 3.0 + c2 / 15.0 + c2 * c2 * 2.0 / 105.0 + c2 * c2 * c2 / 126.0);
    EXPECT_NEAR(adjust("axial_gradient", 0.5, TestKind::Bending).slopeFactor, series, 2e-5);
    EXPECT_NEAR(adjust("axial_gradient", 0.5, TestKind::Bending).peakFactor, 1.0, 1e-12);
}

TEST(ContinuumTruthEffect, MoistureRateGripsScatterAndHandedness) {
    EXPECT_NEAR(adjust("moisture", 0.3, TestKind::Tension, TwistDirection::None, 0.0).slopeFactor, 0.7, 1e-12);
    EXPECT_NEAR(adjust("moisture", 0.3, TestKind::Torsion, TwistDirection::Left, 0.5).peakFactor, 1.0, 1e-12);
    EXPECT_NEAR(adjust("rate", 0.05, TestKind::Bending, TwistDirection::None, 0.5, 0.036).slopeFactor, std::pow(36.0, 0.05), 1e-12);
    EXPECT_DOUBLE_EQ(adjust("grip_compliance", 0.2, TestKind::Tension).gripShare, 0.2);
    EXPECT_DOUBLE_EQ(adjust("grip_compliance", 0.2, TestKind::Bending).gripShare, 0.0);
    EXPECT_NEAR(adjust("strength_scatter", 0.25, TestKind::Tension).peakFactor, 0.85, 1e-12);
    EXPECT_TRUE(adjust("strength_scatter", 0.25, TestKind::Bending).gradualDrop);
    EXPECT_NEAR(adjust("helical_fibres", 0.3, TestKind::Torsion, TwistDirection::Left).slopeFactor, 1.3, 1e-12);
    EXPECT_NEAR(adjust("helical_fibres", 0.3, TestKind::Torsion, TwistDirection::Right).slopeFactor, 0.9, 1e-12);
    EXPECT_THROW(adjust("no_such_effect", 0.3, TestKind::Tension), Error);
    EXPECT_THROW(adjust("section_shape", 0.5, TestKind::Tension), Error);
}

TEST(ContinuumTruthStudy, GripsTakeTheirShareOfTheNominalClampedStiffness) {
    // Share m = 0.25: c = m / ((1 - m) k0), so the nominal specimen's
    // apparent stiffness is 1 / (1/k0 + c) = (1 - m) k0; bending untouched.
    ContinuumTruthParameters p;
    p.moistureGroups = {"I"};
    p.tensionPerGroup = p.bendingPerGroup = p.torsionPerGroupAndDirection = 1;
    p.modulusScatterCv = p.strengthScatterCv = p.radiusScatterCv = 0.0;
    p.effect = {"grip_compliance", 0.25};
    NullFeedback fb;
    const ContinuumTruthStudy s = generateContinuumTruthStudy(p, fb);
    const auto& tests = s.groundTruth.at("tests");
    const auto nominalT = continuumTruthFeatures(p, TestKind::Tension);
    const auto nominalB = continuumTruthFeatures(p, TestKind::Bending);
    const auto nominalR = continuumTruthFeatures(p, TestKind::Torsion);
    EXPECT_NEAR(tests.at(0).at("slope_N_per_mm").get<double>(), 0.75 * nominalT.at("slope_N_per_mm"), 1e-9);
    EXPECT_NEAR(tests.at(1).at("slope_N_per_mm").get<double>(), nominalB.at("slope_N_per_mm"), 1e-9);
    EXPECT_NEAR(tests.at(2).at("slope_Nmm_per_rad").get<double>(), 0.75 * nominalR.at("slope_Nmm_per_rad"), 1e-9);
    EXPECT_EQ(s.groundTruth.at("effect").at("name"), "grip_compliance");
    ASSERT_TRUE(s.study.specimens.at(0).moisturePct.has_value());
    EXPECT_DOUBLE_EQ(*s.study.specimens.at(0).moisturePct, 70.0);  // one group: the middle of 60 to 80 %
}

TEST(ContinuumTruthStudy, TensionAlternatesSpeedsAndTheSectionImageIsTheEllipse) {
    ContinuumTruthParameters p;
    p.moistureGroups = {"I", "II"};
    p.tensionPerGroup = 2;
    p.bendingPerGroup = 1;
    p.torsionPerGroupAndDirection = 1;
    p.tensionSpeedFactors = {1.0, 10.0};
    p.effect = {"section_shape", 2.0};
    NullFeedback fb;
    ContinuumTruthStudy s = generateContinuumTruthStudy(p, fb);
    ASSERT_TRUE(s.study.tests.at(0).rateSi && s.study.tests.at(1).rateSi);
    EXPECT_NEAR(*s.study.tests.at(1).rateSi / *s.study.tests.at(0).rateSi, 10.0, 1e-12);
    EXPECT_DOUBLE_EQ(*s.study.specimens.front().moisturePct, 60.0);
    EXPECT_DOUBLE_EQ(*s.study.specimens.back().moisturePct, 80.0);
    const auto folder = std::filesystem::temp_directory_path() / "petiolab_truth_effect_ellipse";
    std::filesystem::remove_all(folder);
    writeContinuumTruthStudy(s, p, folder);
    const cv::Mat img = cv::imread((folder / "images" / "section.png").string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(img.empty());
    // The ellipse keeps the circle's area (pi 300^2 px) to the pixel edge.
    EXPECT_NEAR(cv::countNonZero(img), std::numbers::pi * 300.0 * 300.0, 0.01 * std::numbers::pi * 300.0 * 300.0);
    std::filesystem::remove_all(folder);
}
