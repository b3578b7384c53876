#pragma once
// Interface of a bond law (registered by name in LawRegistry). It updates one
// bond from the current kinematics of its two spheres and returns the force and
// pure couple on j; the force on i is the opposite, and the lever-arm torques
// follow from the contact point on the axis (DemWorld).
#include <string>

#include "sim/Bond.h"

namespace petiolab::sim {

struct BondKinematics {
    const Vec3& xi;
    const Vec3& xj;
    const Vec3& xiPrev;  // positions at the previous step: the axis the stored
    const Vec3& xjPrev;  // vectors were last aligned with
    const Vec3& vi;
    const Vec3& vj;
    const Vec3& wi;
    const Vec3& wj;
    double ri = 0.0, rj = 0.0;
    double dt = 0.0;
    double reducedMass = 0.0;     // for optional bond damping
    double reducedInertia = 0.0;
};

struct BondResponse {
    Vec3 normal{0, 0, 0};     // unit, i -> j, this step
    double distance = 0.0;    // |xj - xi|
    double leverI = 0.0;      // contact point = xi + leverI n = xj - leverJ n
    double leverJ = 0.0;
    Vec3 forceOnJ{0, 0, 0};
    Vec3 coupleOnJ{0, 0, 0};  // pure couple (twist + bending) on j
    bool justBroke = false;
};

class BondLaw {
public:
    virtual ~BondLaw() = default;
    virtual std::string name() const = 0;
    virtual void update(Bond& bond, const BondConstants& c, const BondKinematics& k, BondResponse& out) const = 0;
};

}  // namespace petiolab::sim
