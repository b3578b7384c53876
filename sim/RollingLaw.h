#pragma once
// Interface of a rolling-resistance law (registered by name in LawRegistry).
// It returns the couple acting on j (the couple on i is its opposite). Only the
// rolling part of the relative spin (perpendicular to the normal) is resisted.
#include <string>

#include "sim/ContactLaw.h"

namespace petiolab::sim {

class RollingLaw {
public:
    virtual ~RollingLaw() = default;
    virtual std::string name() const = 0;
    virtual Vec3 torque(const PairCoefficients& c, const ContactKinematics& k, double normalForce,
                        double normalStiffness, ContactHistory& h) const = 0;
    virtual double storedEnergy(const ContactHistory& /*h*/, double /*kr*/) const { return 0.0; }
    // Whether torque() reads the normal stiffness / keeps a spring in ContactHistory::rolling
    // (the world skips computing or storing what a law does not use).
    virtual bool needsNormalStiffness() const { return false; }
    virtual bool keepsHistory() const { return false; }
};

inline Vec3 rollingSpin(const ContactKinematics& k) {
    return k.relOmega - k.relOmega.dot(k.normal) * k.normal;
}

class NoRolling final : public RollingLaw {
public:
    std::string name() const override { return "none"; }
    Vec3 torque(const PairCoefficients&, const ContactKinematics&, double, double, ContactHistory&) const override {
        return Vec3::Zero();
    }
};

}  // namespace petiolab::sim
