#pragma once
// One parallel bond ("bonding-v2") between two spheres. A bond holds only its
// state; its properties live once per distinct property set in the world's
// table (BondConstants, indexed by `property`), so a million bonds of one
// material cost one entry, and per-bond fields (stiffness or strength varying
// with position or at random) simply make more entries. Stored force and moments
// live in the global frame and are turned with the bond every step
// (ParallelBondLaw), so a rigid rotation adds nothing.
#include <cstdint>

#include "sim/Vec3.h"

namespace petiolab::sim {

struct BondProperties {
    double radius_m = 0.0;             // R_B = disk scale x min(Ri, Rj)
    double normalStiffness_N_per_m3 = 0.0;  // S_n
    double shearStiffness_N_per_m3 = 0.0;   // S_t
    double normalStrength_Pa = 0.0;    // sigma_max (tension + bending)
    double shearStrength_Pa = 0.0;     // tau_max (shear + twist)
    bool operator==(const BondProperties&) const = default;
};

// Everything the step loop needs about a property set, computed once (no pow or
// division per bond and step).
struct BondConstants {
    BondProperties props;
    double area = 0.0;           // A = pi R_B^2
    double polar = 0.0;          // J = pi R_B^4 / 2
    double kn = 0.0, kt = 0.0;   // S_n A, S_t A      (N/m)
    double ktw = 0.0, kb = 0.0;  // S_t J, S_n J / 2  (N m/rad)
    double invArea = 0.0;        // 1/A
    double bendFactor = 0.0;     // R_B / (J/2): bending moment -> normal stress
    double twistFactor = 0.0;    // R_B / J: twisting moment -> shear stress
    static BondConstants from(const BondProperties& p);
};

enum class BondBreakMode : std::uint8_t { None = 0, Normal = 1, Shear = 2 };

struct Bond {
    int i = 0;
    int j = 0;
    std::uint32_t property = 0;  // index into DemWorld::bondConstants()
    BondBreakMode broken = BondBreakMode::None;
    std::uint8_t justBroke = 0;  // set in the step it broke, until the world records the event
    std::uint8_t serial = 0;     // its spheres lie > 1 slab apart: evaluated after the parallel slabs
    // Sign convention (ours, one for the whole solver): normalForce > 0 is TENSION.
    // The study writes tension negative; its criteria read -F_n/A here as +F_n/A.
    double normalForce = 0.0;  // N
    double twistMoment = 0.0;  // N m, about the bond axis, acting on j
    Vec3 shearForce{0, 0, 0};  // N, acting on j
    Vec3 bendMoment{0, 0, 0};  // N m, acting on j
    // Bonded spheres keep their Hertz-Mindlin contact (the study's model); the
    // bond carries that contact's tangential spring, so bonded pairs need no entry
    // in the neighbour list (and keep their contact after the bond breaks).
    Vec3 contactShear{0, 0, 0};
};

// sigma = F_n/A + |M_t| R_B / (J/2); tau = |F_t|/A + |M_n| R_B / J
double bondNormalStress(const Bond& b, const BondConstants& c);
double bondShearStress(const Bond& b, const BondConstants& c);
double bondStoredEnergy(const Bond& b, const BondConstants& c);

struct BondBreakEvent {
    int bond = 0;
    int i = 0;
    int j = 0;
    double time_s = 0.0;
    Vec3 position{0, 0, 0};
    BondBreakMode mode = BondBreakMode::None;
    double normalStress_Pa = 0.0;
    double shearStress_Pa = 0.0;
};

}  // namespace petiolab::sim
