// The SIMD pair batch (sim/HertzPairBatch) that evaluates unbonded Hertz-Mindlin
// contacts without a rolling law.
// References:
//  - Johnson, K. L. (1985) Contact Mechanics, Cambridge UP, eq. (4.22): two elastic
//    spheres pressed together by an approach d carry F = 4/3 E* R*^(1/2) d^(3/2), with
//    1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2 and 1/R* = 1/R1 + 1/R2, along the line of centres.
//  - The pair-at-a-time path (DemWorld::contactPair with HertzMindlinLaw::apply, the
//    path the impact, restitution and friction tests verified before the batch
//    existed): the batch must reproduce its trajectories bit for bit, with clamps,
//    pinned spheres, two materials and radii, sliding contacts and bonds interleaved.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "SimTestSupport.h"
#include "sim/HertzMindlinLaw.h"

using namespace petiolab::sim;
using namespace petiolab::sim::test;

namespace {

// The same law behind a type the world does not recognise as its hot Hertz-Mindlin
// law: the world then takes the generic pair-at-a-time path (virtual calls).
class PairAtATimeHertz final : public ContactLaw {
public:
    std::string name() const override { return "hertz-mindlin (pair at a time)"; }
    void evaluate(const PairCoefficients& c, const ContactKinematics& k, ContactHistory& h,
                  ContactResponse& out) const override {
        law_.evaluate(c, k, h, out);
    }
    double storedEnergy(const PairCoefficients& c, double overlap, double radius, const ContactHistory& h) const override {
        return law_.storedEnergy(c, overlap, radius, h);
    }
    double normalStiffness(const PairCoefficients& c, double overlap, double radius) const override {
        return law_.normalStiffness(c, overlap, radius);
    }

private:
    HertzMindlinLaw law_;
};

constexpr double kE1 = 3.4e6, kE2 = 8.0e6, kNu1 = 0.27, kNu2 = 0.35, kRho = 862.0;

MaterialTable twoMaterials() {
    MaterialTable t;
    const int a = t.add(Material{"petiole", kE1, kNu1, kRho});
    const int b = t.add(Material{"stiffer", kE2, kNu2, kRho});
    t.setInteraction(a, a, InteractionCoefficients{0.3, 0.53, 0.0});
    t.setInteraction(a, b, InteractionCoefficients{0.5, 0.3, 0.0});
    t.setInteraction(b, b, InteractionCoefficients{0.2, 0.8, 0.0});
    return t;
}

std::unique_ptr<DemWorld> world(bool batched, double dt, int threads) {
    WorldSettings s;
    s.timeStep_s = dt;
    s.threads = threads;
    s.parallelThreshold = 0;  // the parallel slab loop even on this small system
    std::unique_ptr<ContactLaw> law = batched ? makeContactLaw("hertz-mindlin") : std::make_unique<PairAtATimeHertz>();
    return std::make_unique<DemWorld>(twoMaterials(), std::move(law), makeRollingLaw("none"), makeBondLaw("bonding-v2"), s);
}

struct State {
    std::vector<Vec3> x, v, w, f, t;
    long rebuilds = 0;
    std::size_t breaks = 0;
    bool operator==(const State&) const = default;
};

// A jittered 9x9x9 lattice, slightly compressed, of two radii and two materials,
// shaken and spun so contacts load, slide, open and close; the bottom layer is a
// clamp moving sideways, one sphere is pinned; optionally bonds on some x-neighbours.
State shake(bool batched, bool bonds, int threads) {
    const int n = 9;
    const double a = 0.98e-3;
    auto w = world(batched, 2e-6, threads);
    auto& p = w->particles();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> jitter(-0.02e-3, 0.02e-3);
    std::normal_distribution<double> vel(0.0, 0.2), spin(0.0, 60.0);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int id = p.add({i * a + jitter(rng), j * a + jitter(rng), k * a + jitter(rng)},
                                     (i + j + k) % 3 == 0 ? 0.45e-3 : 0.5e-3, kRho, (i * 7 + j) % 4 == 0 ? 1 : 0);
                p.v[id] = {vel(rng), vel(rng), vel(rng)};
                p.w[id] = {spin(rng), spin(rng), spin(rng)};
            }
    p.invMass[n * n * n / 2] = 0.0;  // pinned: translation off, rotation free
    KinematicGroup clamp;
    clamp.name = "bottom";
    for (int id = 0; id < n * n; ++id) clamp.members.push_back(id);
    clamp.velocity = {0.02, 0, 0};
    clamp.axis = {0, 0, 1};
    clamp.centre0 = {4 * a, 4 * a, 0};
    clamp.angularSpeed = 20.0;
    w->addGroup(clamp);
    if (bonds) {
        BondProperties b;
        b.radius_m = 0.3e-3;
        b.normalStiffness_N_per_m3 = 2e9;
        b.shearStiffness_N_per_m3 = 3.12e9;
        b.normalStrength_Pa = 1.5e4;  // weak: some break while the test runs
        b.shearStrength_Pa = 1.5e4;
        for (int id = n * n; id + 1 < n * n * n; id += 2)
            if ((id + 1) % n != 0) w->addBond(id, id + 1, b);
    }
    w->initialize();
    w->run(400);
    return {p.x, p.v, p.w, p.f, p.t, w->neighborRebuilds(), w->breakEvents().size()};
}

}  // namespace

TEST(HertzPairBatch, IsolatedPairsCarryJohnsonsHertzForce) {
    // 13 separated pairs (more than one vector of lanes, not a multiple of 8), each
    // pressed by its own approach, of both materials and unequal radii; plus pairs
    // within the neighbour skin but apart, which must carry nothing.
    auto w = world(true, 1e-6, 1);
    auto& p = w->particles();
    struct Pair { int i, j; double Rstar, Estar, d; };
    std::vector<Pair> pairs;
    const double Es[2] = {kE1 / (1 - kNu1 * kNu1), kE2 / (1 - kNu2 * kNu2)};  // E / (1 - nu^2)
    for (int q = 0; q < 16; ++q) {
        const double r1 = 0.5e-3, r2 = q % 2 ? 0.4e-3 : 0.5e-3;
        const int m1 = q % 3 == 0 ? 1 : 0, m2 = q % 5 == 0 ? 1 : 0;
        const double d = q < 13 ? 1e-6 * (1 + q) : -0.02e-3;  // the last three: a gap smaller than the skin
        const Vec3 c(0.01 * q, 0, 0);
        const Vec3 dir = Vec3(1, 0.3 * q, -0.2).normalized();
        const int i = p.add(c, r1, kRho, m1);
        const int j = p.add(c + (r1 + r2 - d) * dir, r2, kRho, m2);
        pairs.push_back({i, j, r1 * r2 / (r1 + r2), 1.0 / (1.0 / Es[m1] + 1.0 / Es[m2]), d});
    }
    w->initialize();  // the first forces: positions only (no spring increment, no velocity)
    ASSERT_EQ(w->contactPairCount(), 16);
    for (const Pair& q : pairs) {
        const Vec3 n = (p.x[q.j] - p.x[q.i]).normalized();
        const double expected = q.d > 0 ? 4.0 / 3.0 * q.Estar * std::sqrt(q.Rstar) * std::pow(q.d, 1.5) : 0.0;
        EXPECT_NEAR(p.f[q.j].dot(n), expected, 1e-9 * (expected + 1e-12)) << "pair " << q.i;
        EXPECT_NEAR((p.f[q.j] - p.f[q.j].dot(n) * n).norm(), 0.0, 1e-12 * (expected + 1e-12));
        EXPECT_EQ(p.f[q.i], -p.f[q.j]);
        // The force lies on the line of centres: no torque on either sphere (to
        // rounding: lever ~0.5 mm times force times a few ulps).
        EXPECT_LE(p.t[q.i].norm(), 1e-15 * expected);
        EXPECT_LE(p.t[q.j].norm(), 1e-15 * expected);
    }
}

TEST(HertzPairBatch, ReproducesThePairAtATimeTrajectoryBitForBit) {
    const State scalar = shake(false, false, 1);
    EXPECT_GT(scalar.rebuilds, 1) << "the shaking should rebuild the neighbour list (contacts open and close)";
    EXPECT_EQ(shake(true, false, 1), scalar);
    EXPECT_EQ(shake(true, false, 2), scalar);
}

TEST(HertzPairBatch, ReproducesThePairAtATimeTrajectoryWithBondsBitForBit) {
    // Bonded pairs run their own contact between a sphere's batched neighbour pairs:
    // the order in which each sphere sums its forces must stay the one of the
    // pair-at-a-time loop.
    const State scalar = shake(false, true, 1);
    EXPECT_GT(scalar.breaks, 0u) << "some bonds should break, to cover the break bookkeeping";
    EXPECT_EQ(shake(true, true, 1), scalar);
    EXPECT_EQ(shake(true, true, 2), scalar);
}
