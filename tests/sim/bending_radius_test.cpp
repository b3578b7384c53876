// Bonded cylinder in bending: stiffness scales with r^4 / L^3 where Euler-Bernoulli
// applies (slender bars). The first pass checked 1/S^3 on short simple-cubic bars
// in three-point bending, whose thick sections shear and whose Hertz supports seat
// (bending_scaling_test.cpp); here two slender cantilevers (L/r = 8) are
// clamped at one end (a kinematic group: no seating) and loaded at the tip, and
// solved to static equilibrium with Cundall damping (static answers do not depend
// on damping or inertia).
//
// References:
//  - Cantilever with an end load: delta = P L^3 / (3 E I) (Timoshenko & Gere,
//    Mechanics of Materials, table of beam deflections, "cantilever, load at the
//    free end"); the Timoshenko shear deflection P L / (kappa G A) with the circle's
//    shear coefficient kappa = 6(1+nu)/(7+6nu) (Cowper 1966, J. Appl. Mech. 33) is
//    subtracted; it is about 0.9 % here (L/r = 8), so the
//    bars are Euler-Bernoulli beams once it is removed.
//  - E I of a bar of parallel bonded chains (simple-cubic lattice, spacing d): each
//    chain is a fibre of axial stiffness S_n A_b per bond length d, so
//    E I = S_n A_b d sum_c (z_c - z_mean)^2 + n_c S_n (J_b/2) d, with A_b = pi R_B^2,
//    J_b = pi R_B^4 / 2 (the bond definitions of DESIGN.md section 1); E A = n_c S_n A_b d.
//  - r^4: the lattice sections chosen (r = 3.5 and 4.5 sphere diameters) have
//    sum_c z_c^2 within 0.3 % of the same fraction of pi r^4 / (4 d^2) (0.916 and
//    0.919 of it), so their stiffness ratio must be (4.5/3.5)^4 (L_thin/L_thick)^3:
//    the disc law r^4 / L^3 (L: free length, clamp face to loaded section).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/DemModel.h"
#include "sim/TimeStep.h"

using namespace petiolab;
using namespace petiolab::sim;

namespace {

constexpr double kD = 1e-3;  // sphere diameter

struct Cantilever {
    double stiffness_N_per_m = 0.0;  // P / tip deflection, shear part removed
    double predicted_N_per_m = 0.0;  // 3 E I / L^3 of the lattice
    double sumZ2 = 0.0;              // sum over the chains of one section of z^2 (m^2)
    int chains = 0;
    long steps = 0;
    double length = 0.0;             // free length (m)
};

Cantilever cantilever(double radius, double length) {
    ModelParameters m;  // the study's calibrated bond values
    m.localDamping = 0.7;
    SpecimenGeometry g;
    g.length_m = length;
    g.radius_m = radius;
    PackingOptions po;
    po.kind = PackingKind::SimpleCubic;
    po.diameter_m = kD;
    DemModel dm = buildDemModel(m, g, po, 1.0, 1, 4.0);
    DemWorld& w = *dm.world;
    Particles& p = w.particles();
    double xMin = 1e300, xMax = -1e300;
    for (const Vec3& x : p.x) xMin = std::min(xMin, x.x()), xMax = std::max(xMax, x.x());
    // Clamp: the first two sections. Load: the last section.
    KinematicGroup clamp;
    clamp.name = "clamp";
    std::vector<int> tip;
    Cantilever out;
    for (int i = 0; i < p.size(); ++i) {
        if (p.x[i].x() < xMin + 1.5 * kD) clamp.members.push_back(i);
        if (p.x[i].x() > xMax - 0.5 * kD) {
            tip.push_back(i);
            out.sumZ2 += p.x[i].z() * p.x[i].z();
        }
    }
    out.chains = static_cast<int>(tip.size());
    w.addGroup(clamp);
    const double L = xMax - (xMin + kD);  // from the clamp's last section to the loaded one
    out.length = L;
    const double Rb = m.bondDiskScale * 0.5 * kD, Ab = std::numbers::pi * Rb * Rb, Jb = 0.5 * std::numbers::pi * std::pow(Rb, 4);
    const double Sn = m.bondNormalStiffness_N_per_m3, St = m.bondShearStiffness_N_per_m3;
    const double EI = Sn * Ab * kD * out.sumZ2 + out.chains * Sn * Jb / 2 * kD;
    // Shear: each chain-to-chain bond resists transverse sliding with S_t A_b per d.
    const double GA = out.chains * St * Ab * kD, nu = m.poisson;
    const double kappa = 6 * (1 + nu) / (7 + 6 * nu);
    out.predicted_N_per_m = 3 * EI / (L * L * L);
    // Load for a tip deflection of L/2000 (small: linear, the bonded spheres' Hertz
    // contacts stay out of it).
    const double P = out.predicted_N_per_m * L / 2000.0;
    for (int i : tip) p.fext[i] = {0, 0, -P / static_cast<double>(tip.size())};
    w.initialize();
    auto deflection = [&] {
        double s = 0;
        for (int i : tip) s += p.x0[i].z() - p.x[i].z();
        return s / static_cast<double>(tip.size());
    };
    double last = 0.0;
    for (int chunk = 0; chunk < 400; ++chunk) {
        w.run(250);
        const double d = deflection();
        if (chunk > 4 && std::abs(d - last) < 1e-4 * std::abs(d)) break;
        last = d;
    }
    out.steps = w.stepCount();
    const double total = deflection();
    const double shear = P * L / (kappa * GA);
    out.stiffness_N_per_m = P / (total - shear);
    return out;
}

}  // namespace

TEST(BondedCylinder, SlenderBendingStiffnessScalesWithRadiusToTheFourthOverLengthCubed) {
    const Cantilever thin = cantilever(3.5e-3, 29e-3);   // free length 27 mm, L/r = 7.7
    const Cantilever thick = cantilever(4.5e-3, 37e-3);  // free length 35 mm, L/r = 7.8
    std::printf("cantilevers: r 3.5 mm %d chains k %.4g N/m (EB %.4g, %ld steps); r 4.5 mm %d chains k %.4g N/m (EB %.4g, %ld steps)\n",
                thin.chains, thin.stiffness_N_per_m, thin.predicted_N_per_m, thin.steps, thick.chains,
                thick.stiffness_N_per_m, thick.predicted_N_per_m, thick.steps);
    // Euler-Bernoulli with the lattice's E I, each bar on its own (3 E I / L^3).
    EXPECT_NEAR(thin.stiffness_N_per_m / thin.predicted_N_per_m, 1.0, 0.03);
    EXPECT_NEAR(thick.stiffness_N_per_m / thick.predicted_N_per_m, 1.0, 0.03);
    // The r^4 law of the disc: both sections hold the same fraction of pi r^4 / (4 d^2) ...
    auto discFraction = [](const Cantilever& c, double r) { return c.sumZ2 / (std::numbers::pi * std::pow(r, 4) / 4 / (kD * kD)); };
    EXPECT_NEAR(discFraction(thin, 3.5e-3), discFraction(thick, 4.5e-3), 0.01);
    // ... so the stiffness ratio is that of r^4 / L^3.
    EXPECT_NEAR(thick.stiffness_N_per_m / thin.stiffness_N_per_m / (std::pow(4.5 / 3.5, 4) * std::pow(thin.length / thick.length, 3)), 1.0,
                0.04);
}
