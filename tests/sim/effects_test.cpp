// The effect seam (sim/effects, issue 13 section 1), checked against what is
// known without the solver:
//  - the depth below the surface: a circle's is R - r; an axis-aligned
//    square's is the nearest side's distance; a disc mask's (the bisecting
//    default) the circle's to within a pixel;
//  - at its null value an effect is not built, and a run naming it is the
//    baseline's bit for bit (a hash of the whole state after the same steps);
//  - axial_gradient in tension: bonds in series along the bar, E(x) = E0
//    r^(x/L - 1/2) over the free length between the clamps [a L, b L] gives
//    E_eff / E0 = (b - a) ln r / (r^(1/2) (r^-a - r^-b)) (integral of dx / E);
//  - grip_compliance: a spring in series behind the crosshead, 1/k' = 1/k + c,
//    and the seating slip d (1 - exp(-c F / d)) on top of it;
//  - rate: bonds scale by (lab strain rate / reference)^n;
//  - moisture: bonds scale by exp(-a ((w - w_opt) / 10 %)^2), w the
//    specimen's recorded moisture content;
//  - strength_scatter: the built strengths follow the Weibull law (K-S) about
//    the calibrated mean, drawn from the seed;
//  - shell_core with the shell through the whole section scales every bond's
//    stiffness, so the tension force at a small elastic stretch scales by the
//    ratio; a thinner shell gives a gain strictly between 1 and the ratio.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <vector>

#include "core/Error.h"
#include "core/Feedback.h"
#include "sim/DemModel.h"
#include "sim/DemRun.h"
#include "sim/DemSimulator.h"
#include "sim/ModelParameters.h"
#include "sim/SectionShape.h"
#include "sim/effects/EffectRegistry.h"
#include "sim/effects/RunConditions.h"
#include "sim/effects/ShellCoreEffect.h"
#include "sim/effects/StrengthScatterEffect.h"
#include "sim/effects/AxialGradientEffect.h"
#include "sim/effects/GripComplianceEffect.h"
#include "sim/effects/MoistureEffect.h"

using namespace petiolab;
using namespace petiolab::sim;

namespace {

// FNV-1a over the bytes of every sphere's position, velocity and spin and
// every bond's stored force and moments.
std::uint64_t stateHash(const DemWorld& w) {
    std::uint64_t h = 1469598103934665603ull;
    auto add = [&](double v) {
        unsigned char b[sizeof v];
        std::memcpy(b, &v, sizeof v);
        for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
    };
    const Particles& p = w.particles();
    for (int i = 0; i < p.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            add(p.x[i][k]);
            add(p.v[i][k]);
            add(p.w[i][k]);
        }
    for (const Bond& b : w.bonds()) {
        add(b.normalForce);
        add(b.twistMoment);
        for (int k = 0; k < 3; ++k) {
            add(b.shearForce[k]);
            add(b.bendMoment[k]);
        }
    }
    return h;
}

SpecimenGeometry bar() {
    SpecimenGeometry g;
    g.radius_m = 2e-3;
    g.length_m = 21e-3;
    return g;
}

ParameterSet withValues(std::map<std::string, double> extra) {
    ParameterSet p = ModelParameters{}.toParameterSet("study");
    for (const auto& [k, v] : extra) p.values[k] = v;
    return p;
}

std::uint64_t hashAfterSteps(const ParameterSet& set, int steps) {
    PackingOptions po;
    po.diameter_m = 1e-3;
    DemModel dm = buildDemModel(ModelParameters::fromParameterSet(set), bar(), po, 1.0, 1);
    // A shake: every sphere moves, so bonds stretch, shear, bend and twist.
    Particles& p = dm.world->particles();
    for (int i = 0; i < p.size(); ++i) {
        p.v[i] = Vec3(0.01 * std::sin(i), 0.01 * std::cos(1.3 * i), 0.005 * std::sin(0.7 * i));
        p.w[i] = Vec3(std::cos(i), 0.0, std::sin(2.0 * i));
    }
    for (int s = 0; s < steps; ++s) dm.world->step();
    return stateHash(*dm.world);
}

// The force at the end of a small elastic stretch (0.1 % of the length).
// The force at a small elastic stretch of the bar (0.1 %), at the lab's
// speed labRate_m_per_s (0: the default) and the specimen's moisture (< 0:
// not recorded).
double tensionForce(const ParameterSet& set, double labRate_m_per_s = 0.0, double moisturePct = -1.0) {
    SimulationProtocol p;
    p.kind = TestKind::Tension;
    if (labRate_m_per_s > 0.0) p.rateSi = labRate_m_per_s;
    p.moisturePct = moisturePct;
    p.endDisplacement = 0.001 * bar().length_m;
    DemRunSettings s;
    s.preset = "coarse";
    NullFeedback quiet;
    const DemRunReport r = runDemTest(set, bar(), p, s, quiet);
    EXPECT_TRUE(r.test.quasiStatic);
    EXPECT_EQ(r.events.size(), 0u);  // elastic: no bond broke
    return r.test.curve.y.back();
}

}  // namespace

TEST(Effects, DepthBelowTheSurfaceOfSimpleSections) {
    const CircleSection c(2e-3);
    EXPECT_DOUBLE_EQ(c.distanceToBoundary(0.0, 0.0), 2e-3);
    EXPECT_NEAR(c.distanceToBoundary(0.6e-3, 0.8e-3), 1e-3, 1e-15);
    EXPECT_NEAR(c.distanceToBoundary(3e-3, 0.0), -1e-3, 1e-15);
    const PolygonSection sq({{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}});
    EXPECT_NEAR(sq.distanceToBoundary(0.3, 0.1), 0.7, 1e-12);
    EXPECT_NEAR(sq.distanceToBoundary(1.5, 0.0), -0.5, 1e-12);
    // A disc of radius 50 px, pixel 0.1 mm: the default (bisection) to a pixel.
    const int n = 120;
    std::vector<unsigned char> px(n * n, 0);
    for (int r = 0; r < n; ++r)
        for (int k = 0; k < n; ++k)
            if (std::hypot(k + 0.5 - 60.0, r + 0.5 - 60.0) <= 50.0) px[r * n + k] = 255;
    const MaskSection m(px, n, n, 1e-4);
    EXPECT_NEAR(m.distanceToBoundary(0.0, 0.0), 5e-3, 1.5e-4);
    EXPECT_NEAR(m.distanceToBoundary(3e-3, 0.0), 2e-3, 1.5e-4);
    EXPECT_NEAR(m.distanceToBoundary(6e-3, 0.0), -1e-3, 1.5e-4);
}

TEST(Effects, TheCatalogueNamesItsEffectsAndRefusesBadValues) {
    std::vector<std::string> names;
    for (const auto& e : effectCatalogue()) names.push_back(e.name);
    EXPECT_NE(std::find(names.begin(), names.end(), "shell_core"), names.end());
    for (const char* n : {"axial_gradient", "grip_compliance", "rate", "strength_scatter", "moisture"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    EXPECT_TRUE(isEffectParameter("shell_core_stiffness_ratio"));
    EXPECT_FALSE(isEffectParameter("bond_normal_stiffness_N_per_m3"));
    EXPECT_TRUE(activeEffects({{"shell_core_stiffness_ratio", 1.0}, {"shell_core_thickness_m", 5e-4}}).empty());
    EXPECT_EQ(activeEffects({{"axial_gradient_stiffness_ratio", 2.0}}).size(), 1u);
    try {
        ModelParameters::fromParameterSet(withValues({{"shell_core_stiffness_ratio", -2.0}}));
        FAIL() << "a negative stiffness ratio was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("shell_core_stiffness_ratio must be positive"), std::string::npos) << e.what();
    }
    // The null values leave a bond's properties exactly as they were.
    const BondProperties base{1e-4, 2e9, 3e9, 1e6, 7e5};
    for (const Effect* e : {static_cast<const Effect*>(new ShellCoreEffect(5e-4, 1.0)),
                            static_cast<const Effect*>(new AxialGradientEffect(1.0, 1.0))}) {
        BondProperties p = base;
        e->adjustBond(BondSite{Vec3(3e-3, 0.0, 1e-3), 0.83, 1e-4}, p);
        EXPECT_TRUE(p == base) << e->name();
        delete e;
    }
}

TEST(Effects, AtTheirNullValuesARunIsTheBaselineBitForBit) {
    const std::uint64_t baseline = hashAfterSteps(withValues({}), 300);
    EXPECT_EQ(hashAfterSteps(withValues({{"shell_core_thickness_m", 5e-4}, {"shell_core_stiffness_ratio", 1.0}}), 300), baseline);
    EXPECT_EQ(hashAfterSteps(withValues({{"axial_gradient_stiffness_ratio", 1.0}, {"axial_gradient_strength_ratio", 1.0}}), 300),
              baseline);
    EXPECT_EQ(hashAfterSteps(withValues({{"strength_scatter_cov", 0.0}}), 300), baseline);
    EXPECT_EQ(hashAfterSteps(withValues({{"rate_exponent", 0.0}, {"rate_reference_per_s", 1e-3}}), 300), baseline);
    EXPECT_EQ(hashAfterSteps(withValues({{"grip_compliance_m_per_N", 0.0}}), 300), baseline);
    EXPECT_EQ(hashAfterSteps(withValues({{"grip_compliance_m_per_N", 0.0}, {"grip_slip_m", 0.0}, {"grip_slip_rad", 0.0}}), 300),
              baseline);
    EXPECT_EQ(hashAfterSteps(withValues({{"moisture_sensitivity", 0.0}, {"moisture_optimum_pct", 60.0}}), 300), baseline);
    // And away from it the state differs (the hash sees the bonds).
    EXPECT_NE(hashAfterSteps(withValues({{"shell_core_thickness_m", 5e-4}, {"shell_core_stiffness_ratio", 2.0}}), 300), baseline);
}

TEST(Effects, AxialGradientInTensionIsStiffnessInSeries) {
    const double r = 16.0;
    const double gain = tensionForce(withValues({{"axial_gradient_stiffness_ratio", r}})) / tensionForce(withValues({}));
    // The seventh-of-the-length clamps (no grip given): free between 1/7 and 6/7.
    const double a = 1.0 / 7.0, b = 6.0 / 7.0;
    const double theory = (b - a) * std::log(r) / (std::sqrt(r) * (std::pow(r, -a) - std::pow(r, -b)));
    EXPECT_NEAR(theory, 0.8535, 1e-3);  // worked by hand
    std::cout << "axial gradient x" << r << ": tension gain " << gain << ", series theory " << theory << "\n";
    EXPECT_NEAR(gain / theory, 1.0, 0.03);
}

TEST(Effects, AShellThroughTheWholeSectionScalesTheTensionStiffnessByItsRatio) {
    const double base = tensionForce(withValues({}));
    const double whole = tensionForce(withValues({{"shell_core_thickness_m", 1.0}, {"shell_core_stiffness_ratio", 3.0}}));
    EXPECT_NEAR(whole / base, 3.0, 0.03 * 3.0);
    const double shell = tensionForce(withValues({{"shell_core_thickness_m", 0.5e-3}, {"shell_core_stiffness_ratio", 3.0}}));
    std::cout << "shell x3: whole section " << whole / base << ", 0.5 mm shell " << shell / base << "\n";
    EXPECT_GT(shell / base, 1.05);
    EXPECT_LT(shell / base, 2.95);
}

// strength_scatter: the built bonds' strengths against the Weibull law they
// are drawn from. Kolmogorov-Smirnov: at the 1 % level the largest gap
// between the sample's and the law's distribution stays below 1.63 / sqrt(n);
// the mean is the calibrated strength within 3 standard errors (the law's
// variance Gamma(1 + 2/m) / Gamma(1 + 1/m)^2 - 1 for mean 1). The effect is
// given the coefficient of variation of Weibull m = 5 by the textbook moments
// (Weibull 1951; e.g. NIST/SEMATECH e-Handbook 1.3.6.6.8), so the test checks
// its inversion to m too.
TEST(Effects, StrengthScatterDrawsWeibullStrengthsAboutTheCalibratedMean) {
    const double m = 5.0;
    const double cov = std::sqrt(std::tgamma(1.0 + 2.0 / m) / std::pow(std::tgamma(1.0 + 1.0 / m), 2) - 1.0);
    EXPECT_NEAR(cov, 0.229, 5e-4);
    EXPECT_NEAR(StrengthScatterEffect(cov).weibullModulus(), m, 1e-9);
    const ModelParameters base = ModelParameters::fromParameterSet(withValues({}));
    auto strengths = [&](std::uint64_t seed) {
        PackingOptions po;
        po.diameter_m = 0.6e-3;
        po.seed = seed;
        DemModel dm = buildDemModel(ModelParameters::fromParameterSet(withValues({{"strength_scatter_cov", cov}})),
                                    bar(), po, 1.0, 1);
        std::vector<double> x;
        for (const Bond& b : dm.world->bonds()) {
            const BondProperties& p = dm.world->bondConstants(b).props;
            x.push_back(p.normalStrength_Pa / base.bondNormalStrength_Pa);
            EXPECT_DOUBLE_EQ(p.shearStrength_Pa / base.bondShearStrength_Pa, x.back());  // one draw, both modes
        }
        return x;
    };
    std::vector<double> x = strengths(7);
    const std::size_t n = x.size();
    ASSERT_GT(n, 1000u);
    std::sort(x.begin(), x.end());
    const double lambda = 1.0 / std::tgamma(1.0 + 1.0 / m);
    double d = 0.0, mean = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double F = 1.0 - std::exp(-std::pow(x[i] / lambda, m));
        d = std::max({d, std::abs(F - static_cast<double>(i) / n), std::abs(F - static_cast<double>(i + 1) / n)});
        mean += x[i] / n;
    }
    EXPECT_LT(d, 1.63 / std::sqrt(static_cast<double>(n))) << n << " bonds";
    const double sd = std::sqrt(std::tgamma(1.0 + 2.0 / m) / std::pow(std::tgamma(1.0 + 1.0 / m), 2) - 1.0);
    EXPECT_NEAR(mean, 1.0, 3.0 * sd / std::sqrt(static_cast<double>(n)));
    // The seed decides the draws: the same seed the same specimen, another a different one.
    EXPECT_EQ(strengths(7), strengths(7));
    EXPECT_NE(strengths(7), strengths(8));
}

// The exponential law is Weibull m = 1, of coefficient of variation 1; a
// scatter of 0 or below, or above 1, is refused with the parameter's name.
TEST(Effects, StrengthScatterTakesItsWeibullModulusFromTheCoefficientOfVariation) {
    EXPECT_NEAR(StrengthScatterEffect::weibullModulusFor(1.0), 1.0, 1e-9);
    EXPECT_GT(StrengthScatterEffect::weibullModulusFor(0.03), StrengthScatterEffect::weibullModulusFor(0.5));
    for (double bad : {0.0, -0.1, 1.5, std::nan("")}) {
        try {
            StrengthScatterEffect e(bad);
            ADD_FAILURE() << bad << " accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("strength_scatter_cov"), std::string::npos);
        }
    }
}

TEST(Effects, ADrawingEffectMakesALatticeRunDependOnItsSeed) {
    DemSimulator dem;
    SimulationRequest q;
    q.preset = "coarse";  // a lattice: the seed alone changes nothing
    q.parameters = withValues({});
    EXPECT_FALSE(dem.dependsOnSeed(q));
    q.parameters = withValues({{"strength_scatter_cov", 0.23}});
    EXPECT_TRUE(dem.dependsOnSeed(q));  // replicates are real replicates
    q.parameters = withValues({{"strength_scatter_cov", 0.0}});
    EXPECT_FALSE(dem.dependsOnSeed(q));
}

// grip_compliance: springs in series. The specimen follows the same path (its
// force curve is the baseline's bit for bit); the crosshead travels c F more,
// so the apparent secant stiffness obeys 1/k' = 1/k + c. Bending has no grips.
TEST(Effects, GripComplianceIsASpringInSeriesWithTheClampedSpecimen) {
    auto run = [](TestKind kind, std::map<std::string, double> extra) {
        SimulationProtocol p;
        p.kind = kind;
        p.endDisplacement = kind == TestKind::Torsion ? 0.05 : 0.001 * bar().length_m;
        if (kind == TestKind::Bending) p.span_m = 15e-3, p.endDisplacement = 0.2e-3;
        DemRunSettings s;
        s.preset = "coarse";
        NullFeedback quiet;
        return runDemTest(withValues(extra), bar(), p, s, quiet).test.curve;
    };
    const double c = 2e-5;  // m/N: 20 um per newton
    const Curve base = run(TestKind::Tension, {}), soft = run(TestKind::Tension, {{"grip_compliance_m_per_N", c}});
    ASSERT_EQ(base.y.size(), soft.y.size());
    EXPECT_TRUE(base.y == soft.y);
    const double k = base.y.back() / base.x.back(), kApparent = soft.y.back() / soft.x.back();
    EXPECT_NEAR(1.0 / kApparent, 1.0 / k + c, 1e-9 / k);
    const double cr = 3.0;  // rad per N m
    const Curve tb = run(TestKind::Torsion, {}), ts = run(TestKind::Torsion, {{"grip_compliance_rad_per_N_m", cr}});
    EXPECT_TRUE(tb.y == ts.y);
    EXPECT_NEAR(ts.x.back(), tb.x.back() + cr * tb.y.back(), 1e-12);
    const Curve bb = run(TestKind::Bending, {}), bs = run(TestKind::Bending, {{"grip_compliance_m_per_N", c}});
    EXPECT_TRUE(bb.x == bs.x);
    EXPECT_TRUE(bb.y == bs.y);
    // Slip d = 5 um: the same specimen path; the crosshead reads x + c F +
    // d (1 - exp(-c F / d)) at every sample (by hand from the rigid run).
    const double d = 5e-6;
    const Curve slip = run(TestKind::Tension, {{"grip_compliance_m_per_N", c}, {"grip_slip_m", d}});
    ASSERT_EQ(slip.x.size(), base.x.size());
    EXPECT_TRUE(slip.y == base.y);
    for (std::size_t i = 0; i < base.x.size(); i += 7)
        EXPECT_NEAR(slip.x[i], base.x[i] + c * base.y[i] + d * (1.0 - std::exp(-c * std::abs(base.y[i]) / d)), 1e-15) << i;
    // Its toe: at small loads the grips give twice their compliance.
    VirtualTestOptions seating;
    seating.kind = TestKind::Tension;
    seating.gripCompliance = c;
    seating.gripSlip = d;
    EXPECT_NEAR(seating.crossheadReading(0.0, 1e-4), 2.0 * c * 1e-4, 1e-3 * c * 1e-4);
    EXPECT_THROW(GripComplianceEffect(0.0, 0.0, 1e-5, 0.0), Error);  // a slip without its spring
}

// rate: the lab strain rates worked by hand, and two tension runs at lab
// speeds 10x apart with n = 0.1: every bond stiffness scales by 10^0.1, so the
// force at the same small stretch does too (the simulation's own speed-up,
// chosen from the natural period, does not enter).
TEST(Effects, RateScalesTheBondsByTheLabStrainRate) {
    EXPECT_NEAR(labStrainRate(TestKind::Tension, 0.05e-3, 2e-3, 50e-3), 1e-3, 1e-15);              // 0.05 mm/s over 50 mm
    EXPECT_NEAR(labStrainRate(TestKind::Torsion, 0.1, 2e-3, 50e-3), 0.1 * 2e-3 / 50e-3, 1e-15);     // rad/s x r / L
    EXPECT_NEAR(labStrainRate(TestKind::Bending, 5e-3, 3e-3, 50e-3), 12.0 * 3e-3 * 5e-3 / 2.5e-3, 1e-12);
    EXPECT_EQ(labStrainRate(TestKind::Tension, 0.0, 2e-3, 50e-3), 0.0);  // unknown
    auto force = [](double labRate_m_per_s, double n) {
        const ParameterSet set = n > 0 ? withValues({{"rate_exponent", n}, {"rate_reference_per_s", 1e-3}}) : withValues({});
        return tensionForce(set, labRate_m_per_s);
    };
    const double slow = force(1e-5, 0.1), fast = force(1e-4, 0.1), base = force(1e-5, 0.0);
    EXPECT_NEAR(fast / slow, std::pow(10.0, 0.1), 0.005);
    // Free length 15 mm (seventh-of-the-length clamps on 21 mm): 1e-5 m/s is
    // 6.67e-4 /s, so the slow run's bonds hold (6.67e-4 / 1e-3)^0.1 of the calibrated.
    EXPECT_NEAR(slow / base, std::pow(1e-5 / 15e-3 / 1e-3, 0.1), 0.005);
}

// moisture: exp(-a ((w - w_opt) / 10 %)^2) on every bond, worked by hand for
// a = 0.15 and w_opt = 70 %: 1 at 70 %, exp(-0.6) = 0.5488 at 50 %; a
// specimen without a recorded moisture keeps the calibrated bonds. Two
// tension runs, at 50 % and at the optimum: the force at the same small
// stretch differs by that factor, the stiffnesses being linear there.
TEST(Effects, MoistureScalesTheBondsAboutItsOptimum) {
    EXPECT_DOUBLE_EQ(MoistureEffect(0.15, 70.0, 70.0).factor(), 1.0);
    EXPECT_NEAR(MoistureEffect(0.15, 70.0, 50.0).factor(), std::exp(-0.6), 1e-15);
    EXPECT_NEAR(MoistureEffect(0.15, 70.0, 90.0).factor(), std::exp(-0.6), 1e-15);
    EXPECT_DOUBLE_EQ(MoistureEffect(0.15, 70.0, -1.0).factor(), 1.0);
    EXPECT_THROW(MoistureEffect(-0.1, 70.0, 50.0), Error);
    EXPECT_THROW(MoistureEffect(0.1, 170.0, 50.0), Error);
    auto force = [](double moisturePct) {
        return tensionForce(withValues({{"moisture_sensitivity", 0.15}, {"moisture_optimum_pct", 70.0}}), 0.0, moisturePct);
    };
    EXPECT_NEAR(force(50.0) / force(70.0), std::exp(-0.6), 0.005);
}
