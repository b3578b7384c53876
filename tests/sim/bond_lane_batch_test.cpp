// The SIMD bond lanes (sim/BondLaneBatch.h) against the one-bond-at-a-time
// reference path (ParallelBondLaw::apply + DemWorld::contactPair, the code the
// single-bond, objectivity, Hertz and bending tests check against theory): the
// same specimen, run both ways, must follow the same trajectory bit for bit,
// through bond breakage, bonded-pair contacts, rolling resistance, bond damping
// and the lanes' scalar fallback for large per-step spins.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "sim/DemModel.h"

using namespace petiolab;
using namespace petiolab::sim;

namespace {

struct Variant {
    std::string rolling = "constant-torque";
    double bondDamping = 0.0;
    double spinKick_rad_per_s = 0.0;  // angular speed given to a few spheres (forces the fallback)
};

struct Trajectory {
    std::vector<Vec3> x, v, w;
    std::vector<Bond> bonds;
    std::vector<BondBreakEvent> events;
    BondPathCounts paths;
};

Trajectory runWith(bool lanes, const Variant& var) {
    ModelParameters m;
    m.bondNormalStrength_Pa = 1.5e4;  // weak: the random shaking breaks some bonds
    m.bondShearStrength_Pa = 1.5e4;
    m.rollingLaw = var.rolling;
    m.bondDampingRatio = var.bondDamping;
    SpecimenGeometry g;
    g.length_m = 0.020;
    g.radius_m = 2.5e-3;
    PackingOptions po;
    po.kind = PackingKind::RandomDense;
    po.diameter_m = 1e-3;
    po.seed = 5;
    DemModel dm = buildDemModel(m, g, po, 1.0, 1);
    DemWorld& w = *dm.world;
    w.setBondPath(lanes ? BondPath::Lanes : BondPath::OneAtATime);
    std::mt19937_64 rng(11);
    std::normal_distribution<double> n01(0.0, 0.2);
    for (auto& v : w.particles().v) v = {n01(rng), n01(rng), n01(rng)};
    if (var.spinKick_rad_per_s > 0)
        for (int i = 0; i < w.particles().size(); i += 37) w.particles().w[i] = {0, 0, var.spinKick_rad_per_s};
    w.initialize();
    w.run(300);
    std::printf("lanes %d: dt %.3g s, %zu of %zu bonds broke\n", lanes ? 1 : 0, w.timeStep(), w.breakEvents().size(),
                w.bonds().size());
    return {w.particles().x, w.particles().v, w.particles().w, w.bonds(), w.breakEvents(), w.bondPathCounts()};
}

void expectSame(const Variant& var, bool expectFallbacks = false) {
    const Trajectory a = runWith(false, var);
    const Trajectory b = runWith(true, var);
    // The comparison means something only if the two runs took different paths.
    EXPECT_EQ(a.paths.lanes, 0);
    EXPECT_GT(b.paths.lanes, 100 * static_cast<long>(b.bonds.size())) << "most bond updates should go through the lanes";
    if (expectFallbacks) {
        EXPECT_GT(b.paths.scalar, 0) << "large spins should send some lanes to the scalar law";
    }
    ASSERT_GT(a.x.size(), 200u);
    EXPECT_FALSE(a.events.empty()) << "the run should break bonds, to cover the break bookkeeping";
    ASSERT_EQ(a.x.size(), b.x.size());
    int differ = 0;
    for (std::size_t i = 0; i < a.x.size(); ++i) differ += (a.x[i] != b.x[i]) || (a.v[i] != b.v[i]) || (a.w[i] != b.w[i]);
    EXPECT_EQ(differ, 0) << "spheres whose state differs between the lanes and the reference path";
    ASSERT_EQ(a.bonds.size(), b.bonds.size());
    int bondsDiffer = 0;
    for (std::size_t k = 0; k < a.bonds.size(); ++k) {
        const Bond &p = a.bonds[k], &q = b.bonds[k];
        bondsDiffer += p.broken != q.broken || p.normalForce != q.normalForce || p.twistMoment != q.twistMoment ||
                       p.shearForce != q.shearForce || p.bendMoment != q.bendMoment || p.contactShear != q.contactShear;
    }
    EXPECT_EQ(bondsDiffer, 0);
    ASSERT_EQ(a.events.size(), b.events.size());
    for (std::size_t k = 0; k < a.events.size(); ++k) {
        EXPECT_EQ(a.events[k].bond, b.events[k].bond);
        EXPECT_EQ(a.events[k].mode, b.events[k].mode);
        EXPECT_EQ(a.events[k].time_s, b.events[k].time_s);
        EXPECT_EQ(a.events[k].normalStress_Pa, b.events[k].normalStress_Pa);
    }
}

}  // namespace

TEST(BondLanes, ConstantTorqueRollingMatchesTheReferencePathBitForBit) { expectSame(Variant{}); }

TEST(BondLanes, NoRollingMatchesTheReferencePathBitForBit) { expectSame(Variant{"none", 0.0, 0.0}); }

TEST(BondLanes, BondDampingMatchesTheReferencePathBitForBit) { expectSame(Variant{"constant-torque", 0.3, 0.0}); }

TEST(BondLanes, LargeSpinsFallBackToTheScalarLawAndMatch) {
    // 20000 rad/s at dt ~ 1.3e-6 s turns a bond by up to ~1e-2 rad per step: past the
    // series range, so those lanes are done by the scalar law.
    expectSame(Variant{"constant-torque", 0.0, 20000.0}, true);
}
