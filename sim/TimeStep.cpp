#include "sim/TimeStep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace petiolab::sim {

double rayleighTimeStep(double radius, double density, double shearModulus, double poisson) {
    return std::numbers::pi * radius * std::sqrt(density / shearModulus) / (0.1631 * poisson + 0.8766);
}

double bondCriticalTimeStep(const DemWorld& world) {
    const Particles& p = world.particles();
    const int n = p.size();
    std::vector<double> kTrans(static_cast<std::size_t>(n), 0.0), kRot(static_cast<std::size_t>(n), 0.0);
    for (const Bond& b : world.bonds()) {
        if (b.broken != BondBreakMode::None) continue;
        const BondConstants& c = world.bondConstants(b);
        const double kt = std::max(c.kn, c.kt);
        const double kr = std::max(c.ktw, c.kb);
        for (int s : {b.i, b.j}) {
            const double r = p.radius[static_cast<std::size_t>(s)];
            kTrans[static_cast<std::size_t>(s)] += kt;
            kRot[static_cast<std::size_t>(s)] += c.kt * r * r + kr;
        }
    }
    double omega2 = 0.0;
    for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        omega2 = std::max(omega2, 2.0 * kTrans[k] * p.invMass[k]);
        omega2 = std::max(omega2, 2.0 * kRot[k] * p.invInertia[k]);
    }
    if (omega2 <= 0.0) return std::numeric_limits<double>::infinity();
    return 2.0 / std::sqrt(omega2);
}

}  // namespace petiolab::sim
