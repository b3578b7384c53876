#pragma once
// A batch of unbonded sphere-sphere Hertz-Mindlin contacts (no rolling law),
// evaluated lane by lane in SIMD: the world lists up to kLanes neighbour pairs
// (sphere indices, coefficients), computeHertzPairs() gathers and evaluates them all,
// and the world scatters the forces in the pairs' own order, so every sphere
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

// The arrays a batch reads its spheres and springs from (Vec3 arrays seen as
// three doubles per entry; the springs every `springStride` doubles).
struct HertzPairSources {
    const double* x = nullptr;        // positions (m)
    const double* v = nullptr;        // velocities (m/s)
    const double* w = nullptr;        // angular velocities (rad/s)
    const double* radius = nullptr;   // (m)
    const double* invMass = nullptr;  // (1/kg), 0 = immovable
    const double* spring = nullptr;   // tangential springs (ContactHistory::shear) of the pairs
    int springStride = 0;
};

struct HertzPairBatch {
    static constexpr int kLanes = 32;
    // Inputs, per lane: the two spheres (i the lower index, the normal from i to j) and the pair's slot.
    alignas(64) int i[kLanes], j[kLanes], pair[kLanes];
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
void computeHertzPairs(const HertzPairSources& src, HertzPairBatch& batch, int count, double dt);

}  // namespace petiolab::sim
