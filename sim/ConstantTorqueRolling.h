#pragma once
// Constant directional torque (model A of Ai, Chen, Rotter & Ooi 2011, Powder
// Technol. 206; EDEM's "constant directional torque"): |M_r| = mu_r R* F_n,
// opposite to the relative rolling spin. The torque is limited to what stops
// the relative spin within one step, so it never reverses it (no chatter at rest).
// Inline and final: the world's contact loop calls it without a virtual call.
#include <algorithm>
#include <cmath>

#include "sim/RollingLaw.h"

namespace petiolab::sim {

class ConstantTorqueRolling final : public RollingLaw {
public:
    std::string name() const override { return "constant-torque"; }
    Vec3 torque(const PairCoefficients& c, const ContactKinematics& k, double normalForce, double /*normalStiffness*/,
                ContactHistory& /*h*/) const override {
        if (c.rollingFriction == 0.0) return Vec3::Zero();
        const Vec3 spin = rollingSpin(k);
        const double s = spin.norm();
        if (s == 0.0) return Vec3::Zero();
        double magnitude = c.rollingFriction * k.radius * normalForce;
        if (k.inertia > 0.0 && k.dt > 0.0) magnitude = std::min(magnitude, k.inertia * s / k.dt);
        return (-magnitude / s) * spin;
    }
};

}  // namespace petiolab::sim
