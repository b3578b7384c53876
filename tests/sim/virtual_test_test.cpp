// Virtual tests on small bonded specimens.
// References:
//  - Packing densities: simple cubic pi/6 = 0.5236, hexagonal close packing
//    pi/(3 sqrt 2) = 0.7405 (Kepler density; Conway & Sloane, Sphere Packings,
//    Lattices and Groups, ch. 1). Finite specimens lose spheres at the outline, so
//    the test checks the density of the interior of a large block.
//  - Elastic scaling of a prismatic bar (Timoshenko & Gere, Mechanics of Materials):
//    tension stiffness EA/L ~ r^2, torsion stiffness GJ/L ~ r^4.
//  - Quasi-static: the response must not depend on the loading speed once the run
//    reports itself quasi-static (the requirement); the reference is the
//    same run at a 3x lower speed-up.
//  - Grips: a bar's tension stiffness is EA / L_free, so the lab's grips (which
//    set L_free) change it by the ratio of the free lengths.
//  - Determinism: identical inputs give identical outputs; the force sums are formed
//    in a fixed order, so 1 and 2 threads must agree bit for bit.
//  - Speed ramp: a half-cosine ramp v(t) = v (1 - cos(pi t / t_r)) / 2 covers
//    v t_r / 2 by t_r (its integral), so a run lengthened by t_r / 2 still reaches the
//    end angle; and an impulsive start loads the clamp at once with the wave
//    impedance torque (Kolsky, Stress Waves in Solids, ch. 3: T = rho c_s J omega),
//    which a gradual start avoids.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/Error.h"
#include "core/Feedback.h"
#include "sim/DemModel.h"
#include "sim/DemRun.h"
#include "sim/DemSimulator.h"
#include "sim/Packing.h"

using namespace petiolab;
using namespace petiolab::sim;

namespace {

ParameterSet studyParameters() {
    ModelParameters m;  // the study's calibrated values are the defaults
    return m.toParameterSet("study");
}

DemRunReport runSmall(TestKind kind, double radius, double length, double speedup, int threads = 1,
                      const std::string& packing = "sc", double end = 0.0, double ramp = 0.05) {
    SpecimenGeometry g;
    g.length_m = length;
    g.radius_m = radius;
    SimulationProtocol p;
    p.kind = kind;
    p.span_m = 0.8 * length;
    p.endDisplacement = end;
    DemRunSettings s;
    s.preset = "default";
    s.diameter_m = 1e-3;
    s.packing = packing;
    s.speedup = speedup;
    s.threads = threads;
    s.curvePoints = 100;
    s.rampFraction = ramp;
    NullFeedback fb;
    return runDemTest(studyParameters(), g, p, s, fb);
}

}  // namespace

TEST(Packing, LatticeDensitiesMatchKeplerAndCubic) {
    // Density of the spheres whose centres lie in the inner half of a large square prism.
    for (auto [kind, expected] : {std::pair{PackingKind::SimpleCubic, std::numbers::pi / 6},
                                  std::pair{PackingKind::HexagonalClosePacked, std::numbers::pi / (3 * std::sqrt(2.0))}}) {
        const double h = 10e-3, L = 20e-3, d = 1e-3;
        PolygonSection square({{-h, -h}, {h, -h}, {h, h}, {-h, h}});
        PackingOptions o;
        o.kind = kind;
        o.diameter_m = d;
        const Packing p = packExtrudedSection(square, L, o);
        // Probe box spanning whole lattice periods (half-open): SC d x d x d; HCP
        // (along x) d, (y) sqrt(3) d, (z) 2 layers = 2 sqrt(6)/3 d.
        const bool sc = kind == PackingKind::SimpleCubic;
        const double py = sc ? d : std::sqrt(3.0) * d, pz = sc ? d : 2.0 * std::sqrt(6.0) / 3.0 * d;
        const double y0 = -2.3 * py, z0 = -2.3 * pz, x0 = 5.3e-3;
        const double Y = 5 * py, Z = 5 * pz, X = 10 * d;
        double vol = 0;
        for (std::size_t i = 0; i < p.centres.size(); ++i) {
            const Vec3& c = p.centres[i];
            if (c.y() >= y0 && c.y() < y0 + Y && c.z() >= z0 && c.z() < z0 + Z && c.x() >= x0 && c.x() < x0 + X)
                vol += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radii[i], 3);
        }
        EXPECT_NEAR(vol / (X * Y * Z), expected, 1e-9) << toString(kind);
    }
}

TEST(Packing, RandomDenseIsSeededAndOverlapFree) {
    CircleSection c(2.5e-3);
    PackingOptions o;
    o.kind = PackingKind::RandomDense;
    o.diameter_m = 1e-3;
    o.seed = 7;
    const Packing a = packExtrudedSection(c, 10e-3, o), b = packExtrudedSection(c, 10e-3, o);
    ASSERT_EQ(a.centres.size(), b.centres.size());
    for (std::size_t i = 0; i < a.centres.size(); ++i) EXPECT_EQ(a.centres[i], b.centres[i]);
    double worst = 0;
    for (std::size_t i = 0; i < a.centres.size(); ++i)
        for (std::size_t j = i + 1; j < a.centres.size(); ++j)
            worst = std::max(worst, (a.radii[i] + a.radii[j] - (a.centres[i] - a.centres[j]).norm()) / 0.5e-3);
    EXPECT_LT(worst, 0.01);  // overlaps below 1 % of the radius
    o.seed = 8;
    const Packing d = packExtrudedSection(c, 10e-3, o);
    EXPECT_NE(d.centres.front(), a.centres.front());
}

// Tension: 0.1 mm at the lab's 0.05 mm/s is 2 s; speed-up 500 loads in 4 ms, about
// three axial wave round trips of a 20 mm bar of this lattice.
TEST(VirtualTests, TensionStiffnessScalesWithRadiusSquared) {
    const DemRunReport a = runSmall(TestKind::Tension, 1.5e-3, 20e-3, 500.0, 1, "sc", 0.1e-3);
    const DemRunReport b = runSmall(TestKind::Tension, 3e-3, 20e-3, 500.0, 1, "sc", 0.1e-3);
    ASSERT_TRUE(a.test.quasiStatic && b.test.quasiStatic);
    const double ratio = b.test.features.at("slope_N_per_mm") / a.test.features.at("slope_N_per_mm");
    // Same simple-cubic lattice and length: the bar is parallel bonded chains, so the
    // stiffness ratio is the ratio of chain counts, i.e. of particle counts. The
    // equal-moment packing clips each section to match J/A, not A, so at 3 and 6
    // particles across the chain ratio is near, not at, the continuum (3/1.5)^2 = 4.
    const double chains = double(b.info.particles) / a.info.particles;
    EXPECT_NEAR(ratio / chains, 1.0, 0.05);
    EXPECT_NEAR(chains / 4.0, 1.0, 0.25);
}

TEST(VirtualTests, TheLabsGripsSetTheFreeLength) {
    // 30 mm bar: by convention clamped a seventh at each end (free 21.4 mm); with
    // the lab's 10 mm grips it is free over 10 mm, so 2.14x stiffer.
    auto tension = [](double grip) {
        SpecimenGeometry g;
        g.length_m = 30e-3;
        g.radius_m = 2e-3;
        SimulationProtocol p;
        p.kind = TestKind::Tension;
        p.endDisplacement = 0.05e-3;
        p.grip_m = grip;
        DemRunSettings s;
        s.preset = "default";
        s.diameter_m = 1e-3;
        s.packing = "sc";
        s.curvePoints = 100;  // loaded over the preset's natural periods of each free length
        NullFeedback fb;
        return runDemTest(studyParameters(), g, p, s, fb);
    };
    const DemRunReport convention = tension(0.0), gripped = tension(10e-3);
    ASSERT_TRUE(convention.test.quasiStatic) << convention.test.warnings.back();
    ASSERT_TRUE(gripped.test.quasiStatic) << gripped.test.warnings.back();
    EXPECT_NEAR(convention.diagnostics.at("gauge_length_mm"), 30.0 * 5.0 / 7.0, 1e-9);
    EXPECT_NEAR(gripped.diagnostics.at("gauge_length_mm"), 10.0, 1e-9);
    const double ratio = gripped.test.features.at("slope_N_per_mm") / convention.test.features.at("slope_N_per_mm");
    // Within the lattice's 1 mm quantisation of each free length (two ends).
    EXPECT_NEAR(ratio, (30.0 * 5.0 / 7.0) / 10.0, 0.25);
    try {
        tension(15e-3);
        FAIL() << "grips that hold the whole specimen";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("grips (15 mm at each end)"), std::string::npos) << e.what();
    }
}

TEST(VirtualTests, TorsionStiffnessScalesWithRadiusToTheFourth) {
    // 0.02 rad at 360 deg/min is 0.19 s in the lab; speed-up 25 loads in 8 ms, about
    // 15 periods of the first torsion mode.
    const DemRunReport a = runSmall(TestKind::Torsion, 2e-3, 20e-3, 25.0, 1, "sc", 0.02);
    const DemRunReport b = runSmall(TestKind::Torsion, 3e-3, 20e-3, 25.0, 1, "sc", 0.02);
    ASSERT_TRUE(a.test.quasiStatic && b.test.quasiStatic);
    const double ratio = b.test.features.at("slope_Nmm_per_rad") / a.test.features.at("slope_Nmm_per_rad");
    EXPECT_NEAR(ratio / std::pow(1.5, 4), 1.0, 0.2);
}

TEST(VirtualTests, QuasiStaticAnswerDoesNotDependOnSpeedup) {
    const double s = 250.0;  // loads in 8 ms
    const DemRunReport fast = runSmall(TestKind::Tension, 1.5e-3, 20e-3, s, 1, "sc", 0.1e-3);
    const DemRunReport slow = runSmall(TestKind::Tension, 1.5e-3, 20e-3, s / 3.0, 1, "sc", 0.1e-3);
    ASSERT_TRUE(fast.test.quasiStatic);
    ASSERT_TRUE(slow.test.quasiStatic);
    EXPECT_NEAR(fast.test.features.at("peak_force_N") / slow.test.features.at("peak_force_N"), 1.0, 0.03);
    EXPECT_NEAR(fast.test.features.at("slope_N_per_mm") / slow.test.features.at("slope_N_per_mm"), 1.0, 0.03);
    // And a far too fast run says so.
    const DemRunReport rushed = runSmall(TestKind::Tension, 1.5e-3, 20e-3, 50 * s, 1, "sc", 0.1e-3);
    EXPECT_FALSE(rushed.test.quasiStatic);
    EXPECT_FALSE(rushed.test.warnings.empty());
}

TEST(VirtualTests, DeterministicAndThreadCountIndependent) {
    // Short: 0.2 mm in 0.4 ms (a few hundred steps) is enough to compare bit for bit.
    const DemRunReport a = runSmall(TestKind::Bending, 2e-3, 16e-3, 100.0, 1, "random", 0.2e-3);
    const DemRunReport b = runSmall(TestKind::Bending, 2e-3, 16e-3, 100.0, 1, "random", 0.2e-3);
    const DemRunReport c = runSmall(TestKind::Bending, 2e-3, 16e-3, 100.0, 2, "random", 0.2e-3);
    ASSERT_EQ(a.test.curve.y.size(), b.test.curve.y.size());
    ASSERT_EQ(a.test.curve.y.size(), c.test.curve.y.size());
    for (std::size_t i = 0; i < a.test.curve.y.size(); ++i) {
        EXPECT_EQ(a.test.curve.y[i], b.test.curve.y[i]);
        EXPECT_EQ(a.test.curve.y[i], c.test.curve.y[i]);  // bit for bit, by construction
    }
    EXPECT_GT(a.test.features.at("peak_force_N"), 0.0);
}

TEST(DemSimulatorInterface, ReturnsCurveFeaturesAndDiagnostics) {
    DemSimulator sim;
    SimulationRequest req;
    req.parameters = studyParameters();
    req.specimen.length_m = 20e-3;
    req.specimen.radius_m = 2e-3;
    req.protocol.kind = TestKind::Torsion;
    req.protocol.direction = TwistDirection::Right;
    req.protocol.endDisplacement = 0.01;
    req.preset = "coarse";
    NullFeedback fb;
    const SimulationResult r = sim.run(req, fb);
    EXPECT_EQ(r.curve.xAxis.quantity, "angle");
    EXPECT_EQ(r.curve.yAxis.labUnit, "N·mm");
    EXPECT_GT(r.features.at("slope_Nmm_per_rad"), 0.0);  // right-handed twist reported as a positive torque
    EXPECT_GT(r.diagnostics.at("time_step_s"), 0.0);
    EXPECT_EQ(r.diagnostics.at("bonds"), sim.lastReport().info.bonds);
    EXPECT_FALSE(sim.version().empty());
}

TEST(DemSimulatorInterface, CancelStopsTheRun) {
    DemSimulator sim;
    SimulationRequest req;
    req.parameters = studyParameters();
    req.specimen.length_m = 20e-3;
    req.specimen.radius_m = 2e-3;
    req.protocol.span_m = 16e-3;
    NullFeedback fb;
    fb.cancel();
    EXPECT_THROW(sim.run(req, fb), CancelledError);
}

TEST(ModelParametersNames, UnknownNameIsAnError) {
    ParameterSet p;
    p.name = "typo";
    p.values["bond_normal_stifness_N_per_m3"] = 1e9;
    EXPECT_THROW(ModelParameters::fromParameterSet(p), Error);
}

TEST(VirtualTest, LiveSampleCallbackSeesTheCurveGrowToTheFinalOne) {
    // The live view's contract: one call per curve sample, the curve so far growing
    // by one point each time, and the last call's curve equal to the result's.
    SpecimenGeometry g;
    g.length_m = 0.012;
    g.radius_m = 1.5e-3;
    SimulationProtocol p;
    p.kind = TestKind::Tension;
    DemRunSettings s;
    s.diameter_m = 1e-3;
    s.packing = "sc";
    s.speedup = 4000;
    s.curvePoints = 40;
    std::size_t calls = 0, lastSize = 0;
    bool growsByOne = true;
    std::vector<double> lastY;
    s.onSample = [&](const DemWorld& world, const Curve& soFar) {
        growsByOne = growsByOne && soFar.y.size() == lastSize + 1 && world.particles().size() > 0;
        lastSize = soFar.y.size();
        lastY = soFar.y;
        ++calls;
    };
    NullFeedback fb;
    const DemRunReport r = runDemTest(studyParameters(), g, p, s, fb);
    EXPECT_TRUE(growsByOne);
    EXPECT_EQ(calls, r.test.curve.y.size());
    EXPECT_EQ(lastY, r.test.curve.y);
}

TEST(VirtualTests, SpeedRampReachesTheEndAngleAndRemovesTheImpulsiveStart) {
    const double end = 20.0 * std::numbers::pi / 180.0;
    const DemRunReport ramped = runSmall(TestKind::Torsion, 2.5e-3, 0.030, 20000, 1, "sc", end, 0.10);
    const DemRunReport jump = runSmall(TestKind::Torsion, 2.5e-3, 0.030, 20000, 1, "sc", end, 0.0);
    const Curve& a = ramped.test.curve;
    const Curve& b = jump.test.curve;
    ASSERT_GT(a.x.size(), 20u);
    // The end angle is reached within one step's turn (the half-cosine covers half its time).
    auto turnPerStep = [&](const DemRunReport& r) {
        const auto& d = r.test.diagnostics;
        return end / (d.at("steps") - 0.5 * d.at("speed_ramp_s") / d.at("time_step_s"));
    };
    EXPECT_NEAR(a.x.back(), end, 1.5 * turnPerStep(ramped));
    EXPECT_NEAR(b.x.back(), end, 1.5 * turnPerStep(jump));
    EXPECT_GT(ramped.test.diagnostics.at("speed_ramp_s"), 0.0);
    // Early on (the first 2 % of the angle) the impulsive start carries the
    // impedance torque; the ramped start only a small part of it.
    auto meanEarly = [&](const Curve& c) {
        double sum = 0;
        int n = 0;
        for (std::size_t i = 1; i < c.x.size() && c.x[i] <= 0.02 * end; ++i, ++n) sum += std::abs(c.y[i]);
        return n > 0 ? sum / n : 0.0;
    };
    const double early = meanEarly(a), earlyJump = meanEarly(b);
    std::printf("torsion torque over the first 2 %% of the angle: %.3g N mm ramped, %.3g N mm impulsive\n", early * 1e3,
                earlyJump * 1e3);
    EXPECT_GT(earlyJump, 0.0);
    EXPECT_LT(early, 0.5 * earlyJump);
}
