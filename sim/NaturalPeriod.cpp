#include "sim/NaturalPeriod.h"

#include <cmath>
#include <numbers>

#include "core/Error.h"
#include "sim/protocols/ProtocolRegistry.h"

namespace petiolab::sim {

NaturalPeriodEstimate firstNaturalPeriod(const DemWorld& world, const SpecimenInfo& info, TestKind kind,
                                         double freeLength_m) {
    return firstNaturalPeriod(world, info, *makeProtocol(kind), freeLength_m);
}

NaturalPeriodEstimate firstNaturalPeriod(const DemWorld& world, const SpecimenInfo& info, const Protocol& protocol,
                                         double freeLength_m) {
    const Particles& p = world.particles();
    const double A = info.sectionArea_m2, L = info.length_m;
    if (!(A > 0.0) || !(L > 0.0) || !(freeLength_m > 0.0) || p.size() == 0)
        throw Error("natural period: the specimen has no section, length or spheres");
    double sumE = 0.0, sumG = 0.0;
    for (const Bond& b : world.bonds()) {
        if (b.broken != BondBreakMode::None) continue;
        const BondConstants& c = world.bondConstants(b);
        const Vec3 l = p.x[b.j] - p.x[b.i];
        const double l2 = l.squaredNorm();
        if (!(l2 > 0.0)) continue;
        const double x2 = l.x() * l.x(), y2 = l.y() * l.y(), z2 = l.z() * l.z();
        sumE += (c.kn * x2 * x2 + c.kt * x2 * (y2 + z2)) / l2;  // uniaxial strain along x
        // Pure shear in the xy and the xz plane, averaged (torsion shears both):
        // u = g/2 (q, x) stretches a bond by g lx lq / l and slides it by the rest.
        auto shear = [&](double q2) {
            const double stretch2 = x2 * q2 / l2;
            return c.kn * stretch2 + c.kt * std::max(0.0, 0.25 * (x2 + q2) - stretch2);
        };
        sumG += 0.5 * (shear(y2) + shear(z2));
    }
    NaturalPeriodEstimate e;
    const double V = A * L;
    e.youngs_Pa = sumE / V;
    e.shear_Pa = sumG / V;
    double mass = 0.0, mz2 = 0.0;
    for (int i = 0; i < p.size(); ++i) {
        mass += p.mass[i];
        mz2 += p.mass[i] * p.x[i].z() * p.x[i].z();
    }
    e.massPerLength_kg_per_m = mass / L;
    const double mu = e.massPerLength_kg_per_m;
    // Second moments of the section as its spheres fill it (about the centroid).
    const double I = A * mz2 / mass;
    if (!(e.youngs_Pa > 0.0) || !(e.shear_Pa > 0.0)) {
        // No bonds: a loose packing has no elastic mode to wait for.
        e.period_s = 0.0;
        e.mode = "no bonds";
        return e;
    }
    SpecimenModuli m;
    m.youngs_Pa = e.youngs_Pa;
    m.shear_Pa = e.shear_Pa;
    m.massPerLength_kg_per_m = mu;
    m.area_m2 = A;
    m.secondMoment_m4 = I;
    const NaturalMode mode = protocol.firstMode(m, freeLength_m);
    e.period_s = mode.period_s;
    e.mode = mode.mode;
    return e;
}

}  // namespace petiolab::sim
