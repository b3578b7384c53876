#include "sim/effects/HelicalFibresEffect.h"

#include <cmath>
#include <numbers>

#include "core/Error.h"

namespace petiolab::sim {

HelicalFibresEffect::HelicalFibresEffect(double gain, double angleDeg, const RunConditions& c)
    : gain_(gain), kind_(c.kind), direction_(c.direction) {
    if (!(gain >= 0.0) || !std::isfinite(gain)) throw Error("helical_fibres: helical_fibres_gain must be zero or positive");
    if (!(angleDeg >= 0.0 && angleDeg <= 90.0)) throw Error("helical_fibres: helical_fibres_angle_deg must lie in [0, 90]");
    const double a = angleDeg * std::numbers::pi / 180.0;
    cosAngle_ = std::cos(a);
    sinAngle_ = std::sin(a);
}

void HelicalFibresEffect::adjustBond(const BondSite& site, BondProperties& p) const {
    const double y = site.position.y(), z = site.position.z();
    bool stretched = false;
    switch (kind_) {
        case TestKind::Tension: stretched = true; break;
        case TestKind::Torsion: stretched = direction_ != TwistDirection::Right; break;
        case TestKind::Bending: stretched = z < 0.0; break;
    }
    const double r = std::hypot(y, z);
    if (!stretched || !(r > 0.0)) return;
    // The fibre direction here: cos a along the axis, sin a about it.
    const Vec3 t(cosAngle_, -sinAngle_ * z / r, sinAngle_ * y / r);
    const double align = site.axis.dot(t);
    const double factor = 1.0 + gain_ * align * align;
    p.normalStiffness_N_per_m3 *= factor;
    p.normalStrength_Pa *= factor;
}

}  // namespace petiolab::sim
