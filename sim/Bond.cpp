#include "sim/Bond.h"

#include <cmath>
#include <numbers>

namespace petiolab::sim {

BondConstants BondConstants::from(const BondProperties& p) {
    BondConstants c;
    c.props = p;
    const double r2 = p.radius_m * p.radius_m;
    c.area = std::numbers::pi * r2;
    c.polar = 0.5 * std::numbers::pi * r2 * r2;
    c.kn = p.normalStiffness_N_per_m3 * c.area;
    c.kt = p.shearStiffness_N_per_m3 * c.area;
    c.ktw = p.shearStiffness_N_per_m3 * c.polar;
    c.kb = p.normalStiffness_N_per_m3 * c.polar / 2.0;
    c.invArea = 1.0 / c.area;
    c.bendFactor = p.radius_m / (c.polar / 2.0);
    c.twistFactor = p.radius_m / c.polar;
    return c;
}

double bondNormalStress(const Bond& b, const BondConstants& c) {
    return b.normalForce * c.invArea + b.bendMoment.norm() * c.bendFactor;
}

double bondShearStress(const Bond& b, const BondConstants& c) {
    return b.shearForce.norm() * c.invArea + std::abs(b.twistMoment) * c.twistFactor;
}

double bondStoredEnergy(const Bond& b, const BondConstants& c) {
    if (b.broken != BondBreakMode::None) return 0.0;
    double e = 0.0;
    if (c.kn > 0) e += b.normalForce * b.normalForce / (2.0 * c.kn);
    if (c.kt > 0) e += b.shearForce.squaredNorm() / (2.0 * c.kt);
    if (c.ktw > 0) e += b.twistMoment * b.twistMoment / (2.0 * c.ktw);
    if (c.kb > 0) e += b.bendMoment.squaredNorm() / (2.0 * c.kb);
    return e;
}

}  // namespace petiolab::sim
