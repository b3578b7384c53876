// The compression protocol (sim/protocols/CompressionProtocol.cpp) against
// the linear-elastic answer of a short cylinder, and the protocol registry.
// References:
//  - A prismatic bar in uniaxial compression (Timoshenko & Goodier, Theory of
//    Elasticity, ch. 1; Timoshenko & Gere, Mechanics of Materials, ch. 2):
//    F = E A delta / L, lateral strain -nu times the axial one.
//  - A simple-cubic lattice loaded along a lattice axis is parallel chains of
//    bonds: each of the N chains between the platens is n = s / d bonds in
//    series, so F / delta = N k_n / n with k_n = S_n pi R_B^2 (the bond's
//    normal stiffness, Potyondy & Cundall 2004, parallel bond). The lateral
//    bonds are neither stretched nor sheared by an axial strain, so the
//    lattice's Poisson's ratio is 0.
//  - Poisson's ratio of a bond network under the affine (Voigt) assumption,
//    nu = (1 - alpha) / (4 + alpha) with alpha = k_t / k_n (see the test).
//  - The same specimen material carries the same E in tension and in
//    compression: the tension slope of a long bar, times its free length over
//    its area, is the E that the short cylinder's compression slope must give
//    (the bonds are linear; the Hertz contacts between bonded neighbours add
//    stiffness only once they overlap, negligible below 0.5 % strain: k_h =
//    2 E* sqrt(R* delta) is under 3 % of k_n there for the study's spheres).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/Error.h"
#include "core/Feedback.h"
#include "core/TestKindTraits.h"
#include "sim/DemRun.h"
#include "sim/ModelParameters.h"
#include "sim/protocols/ProtocolRegistry.h"

using namespace petiolab;
using namespace petiolab::sim;

namespace {

constexpr double kDiameter = 1e-3;

DemRunReport run(TestKind kind, double radius, double length, double end, const std::string& packing,
                 double shearToNormalStiffness = 0.0) {
    SpecimenGeometry g;
    g.length_m = length;
    g.radius_m = radius;
    SimulationProtocol p;
    p.kind = kind;
    p.endDisplacement = end;
    DemRunSettings s;
    s.preset = "default";
    s.diameter_m = kDiameter;
    s.packing = packing;
    s.curvePoints = 100;
    ModelParameters m;
    if (shearToNormalStiffness > 0) m.bondShearStiffness_N_per_m3 = shearToNormalStiffness * m.bondNormalStiffness_N_per_m3;
    NullFeedback fb;
    return runDemTest(m.toParameterSet("study"), g, p, s, fb);
}

}  // namespace

TEST(CompressionProtocol, LatticeCylinderMatchesChainTheoryWithZeroPoisson) {
    // r 2 mm, L 8 mm (L/D = 2), 1 mm spheres: eight layers, the platens hold
    // the first and the last, so seven bonds in series between them.
    const double L = 8e-3;
    const DemRunReport r = run(TestKind::Compression, 2e-3, L, 0.004 * L, "sc");
    ASSERT_TRUE(r.test.quasiStatic) << (r.test.warnings.empty() ? "" : r.test.warnings.front());
    const int layers = static_cast<int>(std::lround(L / kDiameter));
    ASSERT_EQ(r.info.particles % layers, 0) << "a prismatic lattice has the same count in every layer";
    const double chains = static_cast<double>(r.info.particles / layers);
    const ModelParameters m;
    const double rb = m.bondDiskScale * 0.5 * kDiameter;
    const double kn = m.bondNormalStiffness_N_per_m3 * std::numbers::pi * rb * rb;
    const double expected_N_per_mm = chains * kn / (layers - 1) * 1e-3;
    EXPECT_NEAR(r.test.features.at("slope_N_per_mm") / expected_N_per_mm, 1.0, 0.03);
    EXPECT_NEAR(r.test.diagnostics.at("platen_spacing_mm"), (layers - 1) * kDiameter * 1e3, 1e-9);
    ASSERT_TRUE(r.test.features.count("poisson_ratio"));
    EXPECT_NEAR(r.test.features.at("poisson_ratio"), 0.0, 0.02);
    // Compression reads positive, in the lab's axes.
    EXPECT_EQ(r.test.curve.xAxis.quantity, "displacement");
    EXPECT_GT(r.test.features.at("peak_force_N"), 0.0);
}

// alpha = S_t / S_n: the study's 1.56 (shear stiffer than normal) and 0.5.
class ShortCylinder : public ::testing::TestWithParam<double> {};

TEST_P(ShortCylinder, CarriesTheModulusOfTheTensionBarAndTheAffinePoissonRatio) {
    // The shipped packing (hcp, twelve bonds a sphere). E of the material from
    // a 30 mm bar in tension; the linear-elastic answer F = E A delta / s for
    // the 8 mm cylinder between its platens.
    const double alpha = GetParam();
    const DemRunReport bar = run(TestKind::Tension, 2e-3, 30e-3, 0.1e-3, "hcp", alpha);
    const DemRunReport cyl = run(TestKind::Compression, 2e-3, 8e-3, 0.004 * 8e-3, "hcp", alpha);
    ASSERT_TRUE(bar.test.quasiStatic && cyl.test.quasiStatic);
    const double A = bar.info.sectionArea_m2;
    const double E = bar.test.features.at("slope_N_per_mm") * 1e3 * bar.diagnostics.at("gauge_length_mm") * 1e-3 / A;
    const double expected_N_per_mm = E * cyl.info.sectionArea_m2 / (cyl.test.diagnostics.at("platen_spacing_mm") * 1e-3) * 1e-3;
    EXPECT_NEAR(cyl.test.features.at("slope_N_per_mm") / expected_N_per_mm, 1.0, 0.10);
    // A bond network that every bond follows the mean strain (Voigt) has
    // nu = (1 - alpha) / (4 + alpha) (e.g. Liao, Chang, Young & Chang 1997,
    // Int. J. Solids Struct. 34, 4087): negative once the bonds are stiffer
    // in shear than in stretch, as the study's are. A close-packed lattice
    // relaxes little from that affine answer.
    const double affine = (1.0 - alpha) / (4.0 + alpha);
    EXPECT_NEAR(cyl.test.features.at("poisson_ratio"), affine, 0.04) << "alpha " << alpha;
}

INSTANTIATE_TEST_SUITE_P(BondStiffnessRatios, ShortCylinder, ::testing::Values(0.5, 1.56));

TEST(CompressionProtocol, RefusesASpecimenThePlatensWouldFill) {
    EXPECT_THROW(run(TestKind::Compression, 2e-3, 2.5e-3, 0.01e-3, "sc"), Error);
}

TEST(ProtocolRegistry, EveryKindHasAProtocolAndTraits) {
    // Each kind of core/TestKindTraits is a registered protocol of that kind,
    // found by its name, and unknown names are refused.
    for (TestKind k : allTestKinds()) {
        EXPECT_EQ(makeProtocol(k)->kind(), k);
        EXPECT_EQ(makeProtocol(traitsOf(k).name)->kind(), k);
        EXPECT_EQ(parseTestKind(traitsOf(k).name), k);
    }
    EXPECT_EQ(protocolNames().size(), allTestKinds().size());
    EXPECT_THROW(makeProtocol("shear-box"), Error);
}
