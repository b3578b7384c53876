// The start of a calibration from the lab's data (issue 12): slopes and peaks
// read through beam and shaft theory, then the packing's effective-property
// map inverted on the moduli and strengths. Reference values are hand-worked
// for a homogeneous circular bar, E = 3.4 MPa, nu = 0.27, r = 3 mm, tension
// and torsion over 40 mm, three-point bending over a 50 mm span
// (Timoshenko & Gere, Mechanics of Materials):
//   tension  k = E A / L,        F = sigma_t A
//   bending  k = 48 E I / S^3,   F = 4 I MOR / (S c)
//   torsion  b = G J / L,        T = tau J / c
// and for a map with E = e S_n d (e constant), G = g0 alpha S_n d, so
// alpha = (G / E) e / g0 and S_n = E / (e d), S_t = alpha S_n.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fitting/calibration/CalibrationStart.h"

using namespace petiolab;
using namespace petiolab::fitting;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kE = 3.4e6, kNu = 0.27, kG = kE / (2.0 * (1.0 + kNu)), kR = 3e-3, kL = 40e-3, kSpan = 50e-3;
constexpr double kSigma = 0.22e6, kTau = 0.16e6, kD = 0.85e-3;

BondParameterNames names() {
    BondParameterNames n;
    n.normalStiffness = "sn";
    n.shearStiffness = "st";
    n.normalStrength = "sigma";
    n.shearStrength = "tau";
    n.radiusScale = "s";
    n.contactShearModulus = "gc";
    n.poissonRatio = "nu";
    n.particleDiameter = "d";
    return n;
}

EffectivePropertyMap map() {
    EffectivePropertyMap m;
    m.alpha1 = 0.4, m.alpha2 = 0.2;
    m.e1 = m.e2 = 0.6;                              // E = 0.6 S_n d whatever alpha
    m.g1 = 0.5 * m.alpha1, m.g2 = 0.5 * m.alpha2;  // G = 0.5 alpha S_n d
    m.kappa = 0.8;
    m.st = 0.7, m.sq = 0.55, m.sb = 0.7;           // a continuum's MOR = sigma_t
    m.poisson = kNu;
    return m;
}

TestGeometry circle(double length) {
    TestGeometry g;
    g.area_m2 = kPi * kR * kR;
    g.secondMoment_m4 = kPi * std::pow(kR, 4) / 4.0;
    g.polarMoment_m4 = 2.0 * g.secondMoment_m4;
    g.outerDistance_m = kR;
    g.freeLength_m = length;
    return g;
}

CalibrationStartParams params(bool withTorsion, bool withBending) {
    CalibrationStartParams p;
    p.names = names();
    p.base.values = {{"sn", 1e9}, {"st", 1e9}, {"sigma", 1e6}, {"tau", 1e6}, {"s", 1.0}, {"gc", 1e6}, {"nu", kNu}, {"d", 0}};
    p.particleDiameter_m = kD;
    const TestGeometry t = circle(kL), b = circle(kSpan), q = circle(kL);
    MeasuredMechanics tension{TestKind::Tension, kE * t.area_m2 / kL, kSigma * t.area_m2, 0.02, t};
    p.tests.push_back(tension);
    if (withBending)
        p.tests.push_back({TestKind::Bending, 48.0 * kE * b.secondMoment_m4 / std::pow(kSpan, 3),
                           4.0 * b.secondMoment_m4 * kSigma / (kSpan * kR), 0.02, b});
    if (withTorsion)
        p.tests.push_back({TestKind::Torsion, kG * q.polarMoment_m4 / kL, kTau * q.polarMoment_m4 / kR, 0.02, q});
    return p;
}

}  // namespace

TEST(CalibStart, ModuliAndStrengthsOfABarInvertTheMapExactly) {
    const CalibrationStart s = startFromData(map(), params(true, true));
    EXPECT_NEAR(s.youngs_Pa / kE, 1.0, 1e-12);
    EXPECT_NEAR(s.shear_Pa / kG, 1.0, 1e-12);
    const double alpha = (kG / kE) * 0.6 / 0.5;
    const double sn = kE / (0.6 * kD);
    EXPECT_NEAR(s.start.get("sn") / sn, 1.0, 1e-9);
    EXPECT_NEAR(s.start.get("st") / (alpha * sn), 1.0, 1e-6);
    // Contact modulus kappa E / 2(1 + nu); strengths over the map's ratios
    // (tension and bending agree for a continuum: the geometric mean is exact).
    EXPECT_NEAR(s.start.get("gc") / (0.8 * kE / (2.0 * (1.0 + kNu))), 1.0, 1e-12);
    EXPECT_NEAR(s.start.get("sigma") / (kSigma / 0.7), 1.0, 1e-12);
    EXPECT_NEAR(s.start.get("tau") / (kTau / 0.55), 1.0, 1e-12);
    EXPECT_EQ(s.start.get("d"), kD);
    // Ranges x/÷ 1.5 on a log scale around the start; the contact modulus
    // (bending beside another slope) x/÷ 1.5^2.
    ASSERT_EQ(s.stiffnessFactors.size(), 3u);
    EXPECT_EQ(s.stiffnessFactors[0].name, "sn");
    EXPECT_NEAR(s.stiffnessFactors[0].low * 1.5 / sn, 1.0, 1e-9);
    EXPECT_NEAR(s.stiffnessFactors[0].high / 1.5 / sn, 1.0, 1e-9);
    EXPECT_TRUE(s.stiffnessFactors[0].logScale);
    EXPECT_EQ(s.stiffnessFactors[2].name, "gc");
    EXPECT_NEAR(s.stiffnessFactors[2].high / s.stiffnessFactors[2].low, std::pow(1.5, 4), 1e-9);
    ASSERT_EQ(s.strengthFactors.size(), 2u);
    EXPECT_TRUE(s.notes.empty()) << s.notes.front();
}

TEST(CalibStart, AMissingTestIsAssumedAndSaysSo) {
    // Tension only: G from E / 2(1 + nu), tau from von Mises, the contact
    // modulus held (no bending slope to weigh).
    const CalibrationStart s = startFromData(map(), params(false, false));
    EXPECT_NEAR(s.shear_Pa / kG, 1.0, 1e-12);
    EXPECT_NE(s.sources.at("G").find("assumed"), std::string::npos);
    EXPECT_NE(s.sources.at("tau").find("von Mises"), std::string::npos);
    EXPECT_NEAR(s.start.get("tau") / (0.7 * (kSigma / 0.7) / std::sqrt(3.0) / 0.55), 1.0, 1e-12);
    EXPECT_EQ(s.stiffnessFactors.size(), 2u);
    bool held = false;
    for (const auto& n : s.notes) held = held || n.find("contact modulus is held") != std::string::npos;
    EXPECT_TRUE(held);
}

TEST(CalibStart, APackingWhoseStrengthRatioDiffersFromTheLabsSaysThePeaksCannotBothMatch) {
    EffectivePropertyMap m = map();
    m.sb = 1.6 * m.st;  // a packing's MOR is 1.6 x its tensile strength; the bar's is 1
    const CalibrationStart s = startFromData(m, params(true, true));
    bool said = false;
    for (const auto& n : s.notes) said = said || n.find("cannot match both the tension and the bending peak") != std::string::npos;
    EXPECT_TRUE(said);
    // The normal strength lies between the two single-test inversions.
    EXPECT_GT(s.start.get("sigma"), kSigma / m.sb);
    EXPECT_LT(s.start.get("sigma"), kSigma / m.st);
}
