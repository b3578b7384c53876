#pragma once
// Interface of a normal + tangential contact law (DESIGN.md section 2: contact
// laws are small interchangeable classes, registered by name in LawRegistry).
// Convention: body i and body j, unit normal n from i to j, the law returns the
// force acting on j (the force on i is its opposite).
#include <cmath>
#include <string>

#include "sim/Material.h"
#include "sim/Vec3.h"

namespace petiolab::sim {

struct ContactKinematics {
    double overlap = 0.0;     // > 0 while touching (m)
    Vec3 normal{0, 0, 0};     // unit, from i to j
    Vec3 relVelocity{0, 0, 0};  // velocity of j's material point relative to i's, at the contact point
    Vec3 relOmega{0, 0, 0};   // omega_j - omega_i
    double radius = 0.0;      // effective radius R* = Ri Rj / (Ri + Rj)
    double mass = 0.0;        // effective mass m* = mi mj / (mi + mj)
    double inertia = 0.0;     // effective rotational inertia, for rolling-torque limits
    double dt = 0.0;
};

// Per-contact memory, kept across steps and across neighbour-list rebuilds.
struct ContactHistory {
    Vec3 shear{0, 0, 0};     // tangential spring force on j (N)
    Vec3 rolling{0, 0, 0};   // rolling spring torque on j (N m), elastic-plastic rolling only
};

struct ContactResponse {
    Vec3 force{0, 0, 0};      // on j
    double normalForce = 0.0; // elastic normal force magnitude (for friction and rolling), N
};

class ContactLaw {
public:
    virtual ~ContactLaw() = default;
    virtual std::string name() const = 0;
    // Updates the history and returns the force on j. Called only when overlap > 0.
    virtual void evaluate(const PairCoefficients& c, const ContactKinematics& k, ContactHistory& h,
                          ContactResponse& out) const = 0;
    // Elastic energy stored in the contact (normal + tangential springs), J.
    virtual double storedEnergy(const PairCoefficients& c, double overlap, double radius,
                                const ContactHistory& h) const = 0;
    // Normal contact stiffness at a given overlap (N/m), for time-step estimates.
    virtual double normalStiffness(const PairCoefficients& c, double overlap, double radius) const = 0;
};

// Keeps the stored tangential spring in the current tangent plane without
// changing its length (the contact frame turns with the particles).
inline void projectOntoTangentPlane(Vec3& spring, const Vec3& normal) {
    const double len2 = spring.squaredNorm();
    if (len2 == 0.0) return;
    spring -= spring.dot(normal) * normal;
    const double newLen2 = spring.squaredNorm();
    if (newLen2 > 0.0) spring *= std::sqrt(len2 / newLen2);
}

}  // namespace petiolab::sim
