#pragma once
// Up to eight bonded pairs evaluated side by side: the bond ("bonding-v2",
// ParallelBondLaw) and the pair's own Hertz-Mindlin contact (with no or
// constant-torque rolling), the hot combination of a bonded petiole run.
//
// Why: a bonded run spends nearly all its time in this update (hundreds of
// instructions per bond and step done one bond at a time). The world gathers a
// chunk of bonds into these structure-of-arrays lanes, evaluateBondLanes() runs
// the arithmetic as one SIMD loop over the lanes (compiled for AVX-512 and for
// the baseline, picked at run time; the world uses the lanes only where the
// AVX-512 clone runs, see bondLanesPay), and the world scatters the results in
// bond order. The lane code is the scalar code of ParallelBondLaw::apply,
// HertzMindlinLaw::apply, ConstantTorqueRolling::torque and DemWorld::contactPair
// written operation for operation in the same order, so both paths give the same
// numbers (tests/sim/bond_lane_batch_test.cpp compares them).
//
// A lane whose bond turns by a large angle in one step (spin >= 1e-3 rad, where
// the scalar code leaves its Taylor series for cos/sin; or an axis reversed
// within one step) is flagged `needsScalar` and its results are ignored: the
// world evaluates that bond with the scalar law instead.

namespace petiolab::sim {

inline constexpr int kBondLanes = 8;

struct BondLaneSettings {
    double dt = 0.0;              // the increment the springs advance by (0 on the first evaluation)
    double dampingRatio = 0.0;    // the bond law's zeta (0 = undamped, the study's bond)
    bool constantTorqueRolling = false;  // else no rolling resistance
};

struct alignas(64) BondLaneBatch {
    static constexpr int W = kBondLanes;
    // Every lane is evaluated; the world fills a short chunk's spare lanes with
    // copies of lane 0 and ignores their results.

    // --- inputs: the two spheres (i = the bond's lower index) ---
    double xi[3][W], xj[3][W];   // positions now
    double pi[3][W], pj[3][W];   // positions at the previous step (the stored vectors' axis)
    double vi[3][W], vj[3][W];
    double wi[3][W], wj[3][W];
    double ri[W], rj[W];
    double invMassSum[W];        // 1/mi + 1/mj (0: both kinematic)
    double invInertiaSum[W];
    double contactAllowed[W];    // 0: both spheres in one clamp (no contact), else 1
    // --- inputs: the bond's constants (BondConstants) and the pair's contact coefficients ---
    double kn[W], kt[W], ktw[W], kb[W];
    double invArea[W], bendFactor[W], twistFactor[W], normalStrength[W], shearStrength[W];
    double youngs[W], shear[W], beta[W], shearRoot[W], friction[W], rollingFriction[W];
    double intact[W];            // 1: the bond holds, 0: broken earlier (contact only)
    // Which bond property set and material pair the lane's constants were copied
    // from: the gather rewrites them only when they change (a specimen of one
    // material never does after its first chunk). -1: nothing copied yet.
    long constantsKey[W] = {-1, -1, -1, -1, -1, -1, -1, -1};

    // --- state, updated in place ---
    double normalForce[W], twistMoment[W];
    double shearForce[3][W], bendMoment[3][W];
    double contactShear[3][W];

    // --- outputs ---
    double fj[3][W];             // force on j (the force on i is its opposite)
    double ti[3][W], tj[3][W];   // torques on i and j
    double broke[W];             // 1: the bond broke this step
    double brokeNormal[W];       // 1: ... by the normal criterion (else shear)
    double needsScalar[W];       // 1: lane not evaluated, use the scalar law
};

void evaluateBondLanes(BondLaneBatch& b, const BondLaneSettings& s);

// Whether the lanes are faster than one bond at a time on this CPU (AVX-512).
bool bondLanesPay();

}  // namespace petiolab::sim
