// A straight chain of bonded spheres as a beam, against Euler–Bernoulli theory,
// plus energy conservation of an undamped bonded cluster.
// References:
//  - Cantilever with tip load P: w = P L^3 / (3 EI); simply supported beam with a
//    central load: w = P L^3 / (48 EI) (Timoshenko & Gere, Mechanics of Materials,
//    Appendix G, cases 1 and 5 of the deflection tables).
//  - The chain's bending stiffness: each bond is a rotational spring k_b = S_n J/2 over
//    one sphere spacing l, so EI = k_b l (DESIGN.md's bond model). The discrete chain
//    differs from the continuum by the factor 1 - 1/(4 N^2) (midpoint-rule sum of the
//    moment; derived by hand in the comment of each test), far below the 1 % asked.
//  - Energy: with no damping and no breakage, kinetic + stored energy is conserved
//    (the bond is elastic); velocity Verlet keeps the drift bounded.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "SimTestSupport.h"
#include "sim/TimeStep.h"

using namespace petiolab::sim;
using namespace petiolab::sim::test;

namespace {

constexpr double kR = 0.5e-3, kRho = 862.0, kSn = 2.0e9, kSt = 3.12e9, kRB = 1.17 * kR;
constexpr double kGap = 1e-8;                 // a hair of gap: no Hertz contact between neighbours
constexpr double kSpacing = 2 * kR + kGap;

// Chain of n spheres along x, sphere k at x = k * spacing, bonded to its neighbour.
std::unique_ptr<DemWorld> chain(int n, double localDamping) {
    WorldSettings s;
    s.timeStep_s = 1.0;  // set below
    s.localDamping = localDamping;
    auto w = std::make_unique<DemWorld>(singleMaterial(3.4e6, 0.27, kRho, 0.3, 0.53, 0.0),
                                        makeContactLaw("hertz-mindlin"), makeRollingLaw("none"),
                                        makeBondLaw("bonding-v2"), s);
    for (int k = 0; k < n; ++k) w->particles().add({k * kSpacing, 0, 0}, kR, kRho, 0);
    for (int k = 0; k + 1 < n; ++k) w->addBond(k, k + 1, BondProperties{kRB, kSn, kSt, 1e30, 1e30});
    w->setTimeStep(0.5 * bondCriticalTimeStep(*w));
    return w;
}

double bendStiffness() { return kSn * 0.5 * std::numbers::pi * std::pow(kRB, 4) / 2.0; }

// Runs until the largest sphere speed falls below vTol (quasi-static equilibrium).
void settle(DemWorld& w, double vTol, long maxSteps) {
    for (long s = 0; s < maxSteps; ++s) {
        w.run(200);
        double vmax = 0;
        for (const auto& v : w.particles().v) vmax = std::max(vmax, v.norm());
        if (vmax < vTol) return;
    }
}

}  // namespace

TEST(BondedChain, CantileverTipDeflectionMatchesEulerBernoulli) {
    // N = 20 bonds; sphere 0 clamped. Moment at bond k (midpoint x = (k - 1/2) l) is
    // P (L - x); sum of M m / k_b gives w = P l^2 (N^3/3 - N/12) / k_b = P L^3/(3 EI) (1 - 1/(4N^2)).
    const int N = 20;
    auto w = chain(N + 1, 0.7);
    KinematicGroup clamp;
    clamp.name = "clamp";
    clamp.members = {0};
    w->addGroup(clamp);
    const double P = 1e-5;  // N: tip deflection ~ 1e-3 L, linear range
    w->particles().fext[N] = {0, 0, -P};
    settle(*w, 1e-9, 2000);
    const double L = N * kSpacing;
    const double EI = bendStiffness() * kSpacing;
    const double expected = P * L * L * L / (3 * EI);
    const double tip = -w->particles().x[N].z();
    EXPECT_NEAR(tip / expected, 1.0, 0.01);
}

TEST(BondedChain, ThreePointBendingMatchesEulerBernoulli) {
    // Pinned ends (infinite mass, free to turn), load at the middle sphere; with M = N/2
    // bonds per half the unit-load sum gives w = P l^2 (M^3/6 - M/24) / k_b
    // = P L^3/(48 EI) (1 - 1/(4 M^2)).
    const int N = 20;
    auto w = chain(N + 1, 0.7);
    auto& p = w->particles();
    for (int end : {0, N}) p.invMass[end] = 0.0;  // a pin: no translation, rotation free
    // Small load: w/L ~ 5e-5, so the membrane force of the pinned-pinned chain
    // (EA (w/L)^2 with EA = S_n A l) stays far below P.
    const double P = 1e-6;
    p.fext[N / 2] = {0, 0, -P};
    settle(*w, 1e-12, 4000);
    const double L = N * kSpacing;
    const double EI = bendStiffness() * kSpacing;
    const double expected = P * L * L * L / (48 * EI);
    EXPECT_NEAR(-p.x[N / 2].z() / expected, 1.0, 0.01);
}

TEST(BondedCluster, UndampedEnergyDriftBelowOnePermilleOver1e5Steps) {
    // 3x3x3 simple-cubic cluster, 54 bonds, random initial velocities (seeded).
    WorldSettings s;
    s.timeStep_s = 1.0;
    auto w = std::make_unique<DemWorld>(singleMaterial(3.4e6, 0.27, kRho, 1.0, 0.0, 0.0),
                                        makeContactLaw("hertz-mindlin"), makeRollingLaw("none"),
                                        makeBondLaw("bonding-v2"), s);
    auto& p = w->particles();
    auto id = [](int i, int j, int k) { return (k * 3 + j) * 3 + i; };
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) p.add({i * kSpacing, j * kSpacing, k * kSpacing}, kR, kRho, 0);
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) {
                if (i < 2) w->addBond(id(i, j, k), id(i + 1, j, k), BondProperties{kRB, kSn, kSt, 1e30, 1e30});
                if (j < 2) w->addBond(id(i, j, k), id(i, j + 1, k), BondProperties{kRB, kSn, kSt, 1e30, 1e30});
                if (k < 2) w->addBond(id(i, j, k), id(i, j, k + 1), BondProperties{kRB, kSn, kSt, 1e30, 1e30});
            }
    std::mt19937_64 rng(42);
    std::normal_distribution<double> g(0.0, 1e-4);
    for (int i = 0; i < p.size(); ++i) {
        p.v[i] = {g(rng), g(rng), g(rng)};
        p.w[i] = {g(rng) / kR, g(rng) / kR, g(rng) / kR};
    }
    // A tenth of the stability limit: Verlet's bounded energy fluctuation is then
    // 3e-4 of the total (at 0.2 it is 3e-3, and it falls as dt^2: measured).
    w->setTimeStep(0.1 * bondCriticalTimeStep(*w));
    w->initialize();
    const double e0 = w->energies().mechanical();
    double worst = 0.0;
    for (int block = 0; block < 100; ++block) {
        w->run(1000);
        worst = std::max(worst, std::abs(w->energies().mechanical() - e0));
    }
    EXPECT_GT(w->energies().bondStrain, 0.1 * e0);  // the bonds really were loaded
    EXPECT_LT(worst / e0, 1e-3);
}
