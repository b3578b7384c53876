// The parallel force scatter (slabs of three colours, sim/SlabColouring.h) must
// give bit-for-bit the same trajectory on one and on two threads: every sphere
// sums its contributions in one fixed order by construction. The small runs of
// the other tests stay below the parallel threshold, so this one forces the
// parallel path (threshold 0) on a specimen with everything the loops handle:
// bonds (some of which break), unbonded neighbour pairs of a random packing,
// Hertz contacts between bonded spheres, and a wall under gravity.
#include <gtest/gtest.h>

#include <random>

#include "sim/DemModel.h"

using namespace petiolab;
using namespace petiolab::sim;

namespace {

struct Trajectory {
    std::vector<Vec3> x, w;
    std::vector<BondBreakEvent> events;
    Vec3 wallReaction;
};

Trajectory runWith(int threads, int threshold) {
    ModelParameters m;
    m.bondNormalStrength_Pa = 2e4;  // weak: the random shaking breaks some bonds
    m.bondShearStrength_Pa = 2e4;
    SpecimenGeometry g;
    g.length_m = 0.030;
    g.radius_m = 2.5e-3;
    PackingOptions po;
    po.kind = PackingKind::RandomDense;
    po.diameter_m = 1e-3;
    po.seed = 3;
    DemModel dm = buildDemModel(m, g, po, 1.0, threads);
    DemWorld& w = *dm.world;
    w.setParallelThreshold(threshold);
    w.addWall(Wall::plane("floor", {0, 0, -2.6e-3}, {0, 0, 1}, 1));
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n01(0.0, 0.05);
    for (auto& v : w.particles().v) v = {n01(rng), n01(rng), n01(rng) - 0.1};
    w.initialize();
    w.run(300);
    return {w.particles().x, w.particles().w, w.breakEvents(), w.wallReaction(0)};
}

}  // namespace

TEST(ParallelScatter, TwoThreadsGiveTheOneThreadTrajectoryBitForBit) {
    const Trajectory a = runWith(1, 4096);
    const Trajectory b = runWith(2, 0);
    ASSERT_GT(a.x.size(), 400u);
    EXPECT_FALSE(a.events.empty()) << "the run should break bonds, to cover the break bookkeeping";
    EXPECT_NE(a.wallReaction.z(), 0.0) << "the specimen should touch the floor";
    ASSERT_EQ(a.x.size(), b.x.size());
    int differ = 0;
    for (std::size_t i = 0; i < a.x.size(); ++i) differ += (a.x[i] != b.x[i]) || (a.w[i] != b.w[i]);
    EXPECT_EQ(differ, 0);
    ASSERT_EQ(a.events.size(), b.events.size());
    for (std::size_t k = 0; k < a.events.size(); ++k) {
        EXPECT_EQ(a.events[k].bond, b.events[k].bond);
        EXPECT_EQ(a.events[k].time_s, b.events[k].time_s);
    }
    EXPECT_EQ(a.wallReaction, b.wallReaction);
}
