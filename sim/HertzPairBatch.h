#pragma once
// A batch of unbonded sphere-sphere Hertz-Mindlin contacts (no rolling law),
// evaluated lane by lane in SIMD: the world copies up to kLanes neighbour pairs
// into these structure-of-arrays slots (a scalar copy is cheaper here than the
// vector loop assembling each lane's inputs itself: measured on the 32k packing),
// computeHertzPairs() evaluates them all, and the world scatters the forces in the pairs' own order, so every sphere
// still sums its contributions in the same fixed order as one pair at a time.
//
// Why a batch: one pair at a time, the contact is a long chain of dependent
// square roots and divisions (distance, normal, Hertz stiffness, damping, the
// tangent-plane rescale); eight lanes of AVX-512 (four of AVX2) evaluate eight
// chains at once. The kernel performs exactly the operations of
// DemWorld::contactPair + HertzMindlinLaw::apply, in the same order, with no
// fused multiply-add, so every lane gives the scalar result bit for bit on any
// instruction set the dispatcher picks (tests/sim/hertz_pair_batch_test.cpp).
namespace petiolab::sim {

struct HertzPairBatch {
    static constexpr int kLanes = 32;
    // Per lane: the two spheres (i the lower index, the normal from i to j) and the
    // pair's slot in the neighbour list (for the scatter), then what the contact reads.
    alignas(64) int i[kLanes], j[kLanes], pair[kLanes];
    alignas(64) double xi[3][kLanes], xj[3][kLanes];  // positions (m)
    alignas(64) double vi[3][kLanes], vj[3][kLanes];  // velocities (m/s)
    alignas(64) double wi[3][kLanes], wj[3][kLanes];  // angular velocities (rad/s)
    alignas(64) double ri[kLanes], rj[kLanes];        // radii (m)
    alignas(64) double imi[kLanes], imj[kLanes];      // inverse masses (1/kg), 0 = immovable
    alignas(64) double springIn[3][kLanes];           // the pair's tangential spring (ContactHistory::shear)
    // The pair's material coefficients (PairCoefficients).
    alignas(64) double youngs[kLanes], shear[kLanes], beta[kLanes], shearRoot[kLanes], friction[kLanes];
    alignas(64) double sameClamp[kLanes];             // 1: both in one kinematic group (no contact)
    // Outputs: the updated spring (zero once apart), the force on j (the force on i
    // is its opposite) and the torques on i and j.
    alignas(64) double spring[3][kLanes];
    alignas(64) double fj[3][kLanes], ti[3][kLanes], tj[3][kLanes];
    alignas(64) double touching[kLanes];              // 1: in contact (outputs valid), 0: apart
};

// Copies lane `from`'s inputs to lane `to` (padding a batch to whole vectors).
inline void copyHertzLane(HertzPairBatch& b, int from, int to) {
    b.i[to] = b.i[from];
    b.j[to] = b.j[from];
    b.pair[to] = b.pair[from];
    for (int c = 0; c < 3; ++c) {
        b.xi[c][to] = b.xi[c][from];
        b.xj[c][to] = b.xj[c][from];
        b.vi[c][to] = b.vi[c][from];
        b.vj[c][to] = b.vj[c][from];
        b.wi[c][to] = b.wi[c][from];
        b.wj[c][to] = b.wj[c][from];
        b.springIn[c][to] = b.springIn[c][from];
    }
    b.ri[to] = b.ri[from];
    b.rj[to] = b.rj[from];
    b.imi[to] = b.imi[from];
    b.imj[to] = b.imj[from];
    b.youngs[to] = b.youngs[from];
    b.shear[to] = b.shear[from];
    b.beta[to] = b.beta[from];
    b.shearRoot[to] = b.shearRoot[from];
    b.friction[to] = b.friction[from];
    b.sameClamp[to] = b.sameClamp[from];
}

// Evaluates lanes 0 .. count-1 (count <= kLanes) with spring increment time step dt
// (0 while the world evaluates its first forces). The lanes gather their own
// inputs from `src` (vector gathers where the instruction set has them).
void computeHertzPairs(HertzPairBatch& batch, int count, double dt);

}  // namespace petiolab::sim
