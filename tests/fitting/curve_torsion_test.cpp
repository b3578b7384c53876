// Torsion analysis (fitting/curves/CurveAnalysis.h) on synthetic torque-angle
// curves from closed forms (tests/fitting/CurveSynthetic.h): toe, linear part
// of known slope b, plateau at the torsion limit P, sharp drop at x_f. Sizes
// follow DESIGN.md section 1 (peak ~6.5 N·mm, 360°/min): b = 8 N·mm/rad,
// P = 6.5 N·mm, failure at 1.2 rad, 1500 samples to 1.4 rad.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "fitting/curves/CurveAnalysis.h"
#include "tests/fitting/CurveSynthetic.h"

using namespace petiolab::fitting;
using petiolab::testing::SyntheticCurveSpec;
using petiolab::testing::makeSyntheticCurve;

namespace {

SyntheticCurveSpec noisySpec(unsigned long long seed) {
    SyntheticCurveSpec s;
    s.sigma = 0.005 * s.plateau;  // 0.5 % of the peak
    s.seed = seed;
    return s;
}

double sampleStep(const SyntheticCurveSpec& s) { return s.end / static_cast<double>(s.points - 1); }

}  // namespace

TEST(CurveTorsion, NoisyCurveSlopePeakWindowFailure) {
    for (unsigned long long seed = 11; seed <= 15; ++seed) {
        const SyntheticCurveSpec s = noisySpec(seed);
        const TorsionFeatures f = analyseTorsion(makeSyntheticCurve(s));
        EXPECT_NEAR(f.slope_Nm_per_rad(), s.slope, 0.01 * s.slope) << "seed " << seed;
        EXPECT_NEAR(f.peakTorque_Nm(), s.plateau, 0.005 * s.plateau) << "seed " << seed;
        EXPECT_GE(f.curve.linear.from, s.toe) << "seed " << seed;
        EXPECT_LE(f.curve.linear.to, s.linearEnd()) << "seed " << seed;
        // The peak lies on the plateau, before the drop.
        EXPECT_GE(f.angleAtPeak_rad(), s.linearEnd() - 0.02) << "seed " << seed;
        EXPECT_LT(f.angleAtPeak_rad(), s.failureX) << "seed " << seed;
        ASSERT_TRUE(f.failureAngle_rad().has_value()) << "seed " << seed;
        // The last sample before the drop is within one step of x_f.
        EXPECT_NEAR(*f.failureAngle_rad(), s.failureX, 1.01 * sampleStep(s)) << "seed " << seed;
        EXPECT_EQ(f.curve.sign, 1);
        EXPECT_GT(f.curve.linear.fit.r2, 0.99);
        EXPECT_GT(f.slopeSe_Nm_per_rad(), 0.0);
    }
}

TEST(CurveTorsion, CleanCurveIsExact) {
    SyntheticCurveSpec s;
    const TorsionFeatures f = analyseTorsion(makeSyntheticCurve(s));
    EXPECT_NEAR(f.slope_Nm_per_rad(), s.slope, 1e-6 * s.slope);
    EXPECT_NEAR(f.peakTorque_Nm(), s.plateau, 1e-12);
    EXPECT_TRUE(f.curve.linear.consistent);
    // Work to the peak (first plateau point) against the closed-form integral;
    // the trapezoid rule is exact on the linear parts and off by O(h²) on the toe.
    const double expected = petiolab::testing::syntheticWork(s, f.angleAtPeak_rad());
    EXPECT_NEAR(f.curve.workToPeak, expected, 1e-4 * expected);
}

TEST(CurveTorsion, LeftHandedNegativeCurveGivesTheSameMagnitudes) {
    SyntheticCurveSpec right = noisySpec(21);
    SyntheticCurveSpec left = right;
    left.sign = -1.0;
    const TorsionFeatures r = analyseTorsion(makeSyntheticCurve(right));
    const TorsionFeatures l = analyseTorsion(makeSyntheticCurve(left));
    EXPECT_EQ(r.curve.sign, 1);
    EXPECT_EQ(l.curve.sign, -1);
    EXPECT_DOUBLE_EQ(l.slope_Nm_per_rad(), r.slope_Nm_per_rad());
    EXPECT_DOUBLE_EQ(l.peakTorque_Nm(), r.peakTorque_Nm());
    EXPECT_DOUBLE_EQ(l.angleAtPeak_rad(), r.angleAtPeak_rad());
    ASSERT_TRUE(l.failureAngle_rad() && r.failureAngle_rad());
    EXPECT_DOUBLE_EQ(*l.failureAngle_rad(), *r.failureAngle_rad());
    EXPECT_GT(l.slope_Nm_per_rad(), 0.0);
}

TEST(CurveTorsion, NegativeAngleAndTorqueAreMirrored) {
    SyntheticCurveSpec s = noisySpec(22);
    auto c = makeSyntheticCurve(s);
    const TorsionFeatures ref = analyseTorsion(c);
    for (double& v : c.x) v = -v;
    for (double& v : c.y) v = -v;
    const TorsionFeatures m = analyseTorsion(c);
    EXPECT_EQ(m.curve.abscissaSign, -1);
    EXPECT_DOUBLE_EQ(m.slope_Nm_per_rad(), ref.slope_Nm_per_rad());
    EXPECT_DOUBLE_EQ(m.peakTorque_Nm(), ref.peakTorque_Nm());
}

TEST(CurveTorsion, NoDropMeansNoFailurePoint) {
    SyntheticCurveSpec s = noisySpec(23);
    s.failureX = 0;
    const TorsionFeatures f = analyseTorsion(makeSyntheticCurve(s));
    EXPECT_FALSE(f.failureAngle_rad().has_value());
    EXPECT_NEAR(f.peakTorque_Nm(), s.plateau, 0.005 * s.plateau);
}

TEST(CurveTorsion, GradualSofteningIsNotAFailure) {
    // A 20 % decline spread over the whole post-peak range is softening, not
    // the sharp drop of a fracture.
    SyntheticCurveSpec s;
    s.failureX = 0;
    auto c = makeSyntheticCurve(s);
    for (std::size_t i = 0; i < c.size(); ++i)
        if (c.x[i] > 1.0) c.y[i] -= 0.2 * s.plateau * (c.x[i] - 1.0) / 0.4;
    const TorsionFeatures f = analyseTorsion(c);
    EXPECT_FALSE(f.failureAngle_rad().has_value());
}

TEST(CurveTorsion, ModulusHandWorked) {
    // G = L b / K; with the clean curve b = 8 N·mm/rad, L = 70 mm, K = 0.4 mm⁴:
    // G = 70 * 8 / 0.4 = 1400 MPa (same numbers as the lab-unit formula).
    SyntheticCurveSpec s;
    CurveAnalysisOptions o;
    o.length_m = 70e-3;
    o.K_m4 = 0.4e-12;
    o.kLabel = "K_thin";
    const TorsionFeatures f = analyseTorsion(makeSyntheticCurve(s), o);
    ASSERT_TRUE(f.modulus.has_value());
    EXPECT_NEAR(f.modulus->G_Pa, 1400e6, 1400e6 * 1e-6);
    EXPECT_EQ(f.modulus->kLabel, "K_thin");
    const nlohmann::json j = f;
    EXPECT_NEAR(j.at("G_MPa").get<double>(), 1400.0, 1e-3);
    EXPECT_EQ(j.at("K_label"), "K_thin");
    EXPECT_NEAR(j.at("K_mm4").get<double>(), 0.4, 1e-12);
}

TEST(CurveTorsion, UserWindowOverridesDetection) {
    SyntheticCurveSpec s = noisySpec(24);
    CurveAnalysisOptions o;
    o.angleWindowFrom_rad = 0.3;
    o.angleWindowTo_rad = 0.7;
    const TorsionFeatures f = analyseTorsion(makeSyntheticCurve(s), o);
    EXPECT_FALSE(f.curve.linear.automatic);
    EXPECT_GE(f.curve.linear.from, 0.3);
    EXPECT_LE(f.curve.linear.to, 0.7);
    EXPECT_NEAR(f.slope_Nm_per_rad(), s.slope, 0.01 * s.slope);
    // A window in the toe gives a lower slope: the override is really used.
    o.angleWindowFrom_rad = 0.0;
    o.angleWindowTo_rad = 0.08;
    EXPECT_LT(analyseTorsion(makeSyntheticCurve(s), o).slope_Nm_per_rad(), 0.9 * s.slope);
    // An empty window is an error that names the window in degrees.
    o.angleWindowFrom_rad = 3.0;
    o.angleWindowTo_rad = 3.1;
    try {
        analyseTorsion(makeSyntheticCurve(s), o);
        FAIL() << "expected an error";
    } catch (const petiolab::Error& e) {
        EXPECT_NE(std::string(e.what()).find("°"), std::string::npos) << e.what();
    }
}

TEST(CurveTorsion, ModelSlopeAgreementOrWarning) {
    // On the toe + sharp-corner curve no model through the origin reproduces
    // the toe; whatever is chosen, either its initial slope agrees with the
    // window slope within the combined SE or a warning says they do not.
    SyntheticCurveSpec s = noisySpec(25);
    const TorsionFeatures f = analyseTorsion(makeSyntheticCurve(s));
    ASSERT_TRUE(f.curve.models.has_value());
    const ModelFit* best = f.curve.models->best();
    ASSERT_NE(best, nullptr);
    const double z = std::abs(best->initialSlope - f.slope_Nm_per_rad()) /
                     std::hypot(best->initialSlopeSe, f.slopeSe_Nm_per_rad());
    bool warned = false;
    for (const auto& w : f.curve.warnings) warned |= w.find("differ by more than") != std::string::npos;
    EXPECT_EQ(warned, z > 2.0);
    EXPECT_FALSE(f.curve.models->reason.empty());
}

TEST(CurveTorsion, JsonHasTheDocumentedKeysInLabUnits) {
    SyntheticCurveSpec s;
    const TorsionFeatures f = analyseTorsion(makeSyntheticCurve(s));
    const nlohmann::json j = f;
    for (const char* key : {"slope_Nmm_per_rad", "slope_se_Nmm_per_rad", "linear_r2", "linear_from_deg",
                            "linear_to_deg", "peak_torque_Nmm", "angle_at_peak_deg", "failure_angle_deg",
                            "model", "warnings"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_NEAR(j.at("slope_Nmm_per_rad").get<double>(), 8.0, 1e-5);
    EXPECT_NEAR(j.at("peak_torque_Nmm").get<double>(), 6.5, 1e-9);
    EXPECT_NEAR(j.at("failure_angle_deg").get<double>(), 1.2 * 180 / std::numbers::pi, 0.06);
    EXPECT_TRUE(j.at("model").at("name").is_string());
    EXPECT_TRUE(j.at("model").contains("AIC"));
    EXPECT_TRUE(j.at("model").at("parameters").contains("initial_slope_Nmm_per_rad"));
    EXPECT_FALSE(j.contains("G_MPa"));
    // Round trip.
    const TorsionFeatures back = j.get<TorsionFeatures>();
    EXPECT_NEAR(back.slope_Nm_per_rad(), f.slope_Nm_per_rad(), 1e-15);
    EXPECT_NEAR(back.peakTorque_Nm(), f.peakTorque_Nm(), 1e-15);
    ASSERT_TRUE(back.failureAngle_rad().has_value());
    EXPECT_NEAR(*back.failureAngle_rad(), *f.failureAngle_rad(), 1e-12);
    ASSERT_TRUE(back.curve.models && back.curve.models->best());
    EXPECT_EQ(back.curve.models->best()->name, f.curve.models->best()->name);
    EXPECT_NEAR(back.curve.models->best()->parameters[0].value,
                f.curve.models->best()->parameters[0].value,
                1e-12 * std::abs(f.curve.models->best()->parameters[0].value));
}

TEST(CurveTorsion, UnusableCurvesAreErrors) {
    petiolab::Curve tiny;
    tiny.x = {0, 1, 2};
    tiny.y = {0, 1, 2};
    EXPECT_THROW(analyseTorsion(tiny), petiolab::Error);
    petiolab::Curve flat;
    flat.x.resize(50);
    flat.y.assign(50, 0.0);
    for (std::size_t i = 0; i < 50; ++i) flat.x[i] = static_cast<double>(i);
    EXPECT_THROW(analyseTorsion(flat), petiolab::Error);
    petiolab::Curve nan = makeSyntheticCurve(SyntheticCurveSpec{});
    nan.y[10] = std::nan("");
    EXPECT_THROW(analyseTorsion(nan), petiolab::Error);
}

// Issue 16: on a left-handed curve (negative angles) the output prints the
// window as magnitudes; giving those same positive bounds back must select
// the same window (it failed with "must run upward"), and negative bounds
// keep working.
TEST(CurveTorsion, UserWindowOnALeftHandedCurveTakesMagnitudes) {
    SyntheticCurveSpec s = noisySpec(25);
    auto c = makeSyntheticCurve(s);
    for (double& v : c.x) v = -v;
    for (double& v : c.y) v = -v;
    for (const auto& [from, to] : {std::pair{0.3, 0.7}, std::pair{-0.3, -0.7}}) {
        CurveAnalysisOptions o;
        o.angleWindowFrom_rad = from;
        o.angleWindowTo_rad = to;
        const TorsionFeatures f = analyseTorsion(c, o);
        EXPECT_FALSE(f.curve.linear.automatic);
        EXPECT_GE(f.curve.linear.from, 0.3 - 1e-9);
        EXPECT_LE(f.curve.linear.to, 0.7 + 1e-9);
        EXPECT_NEAR(f.slope_Nm_per_rad(), s.slope, 0.01 * s.slope);
    }
}
