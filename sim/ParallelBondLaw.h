#pragma once
// The incremental parallel bond of the study ("Bonding V2", DESIGN.md section 1;
// after Potyondy & Cundall 2004, Int. J. Rock Mech. Min. Sci. 41):
//   dF_n = -v_n S_n A dt    dF_t = -v_t S_t A dt
//   dM_n = -w_n S_t J dt    dM_t = -w_t S_n (J/2) dt
// Before the increments, the stored shear force and bending moment are turned
// with the bond: the minimal rotation that takes last step's axis to this step's
// axis, then the mean spin of the two spheres about the axis. Breakage when
// F_n/A + |M_t| R_B/(J/2) >= sigma_max (mode Normal) or
// |F_t|/A + |M_n| R_B/J >= tau_max (mode Shear), tension positive.
// Optional damping: a viscous force 2 zeta sqrt(k m*) on each relative rate,
// not stored (zeta = dampingRatio; 0 = the study's undamped bond).
//
// This is the hottest code of a bonded run, so the update is inline (the world
// calls it without a virtual call) and uses no trigonometry and only the three
// square roots it cannot avoid: Rodrigues' formula written with the unnormalised
// cross product k = a x b needs no norm (v' = v c + k x v + k (k.v)/(1+c)), and
// the strength criteria compare squares.
#include <cmath>

#include "sim/BondLaw.h"

namespace petiolab::sim {

// Turns v by the minimal rotation that takes unit vector `from` to unit vector `to`.
inline Vec3 rotateMinimal(const Vec3& v, const Vec3& from, const Vec3& to) {
    const Vec3 k = from.cross(to);
    const double c = from.dot(to);
    if (c <= -1.0) return -v;  // antiparallel cannot happen in one step
    return v * c + k.cross(v) + k * (k.dot(v) / (1.0 + c));
}

// Turns v about unit axis by angle (rad), Rodrigues' formula. Per-step spins are
// tiny: below 1e-3 rad the Taylor series to the 4th order is exact to rounding.
inline Vec3 rotateAbout(const Vec3& v, const Vec3& axis, double angle) {
    const double a2 = angle * angle;
    constexpr double k6 = 1.0 / 6.0, k24 = 1.0 / 24.0, k120 = 1.0 / 120.0;  // multiplications, not divisions
    const double c = a2 < 1e-6 ? 1.0 - 0.5 * a2 + a2 * a2 * k24 : std::cos(angle);
    const double s = a2 < 1e-6 ? angle * (1.0 - a2 * k6 + a2 * a2 * k120) : std::sin(angle);
    return v * c + axis.cross(v) * s + axis * (axis.dot(v) * (1.0 - c));
}

class ParallelBondLaw final : public BondLaw {
public:
    explicit ParallelBondLaw(double dampingRatio = 0.0) : dampingRatio_(dampingRatio) {}
    std::string name() const override { return "bonding-v2"; }
    void update(Bond& bond, const BondConstants& c, const BondKinematics& k, BondResponse& out) const override {
        apply(bond, c, k, out);
    }
    double dampingRatio() const { return dampingRatio_; }

    [[gnu::always_inline]] inline void apply(Bond& b, const BondConstants& c, const BondKinematics& k, BondResponse& out) const;

private:
    double dampingRatio_;
};

inline void ParallelBondLaw::apply(Bond& b, const BondConstants& c, const BondKinematics& k, BondResponse& out) const {
    out.justBroke = false;
    const Vec3 d = k.xj - k.xi;
    const double dist = d.norm();
    const Vec3 n = d * (1.0 / dist);
    out.normal = n;
    out.distance = dist;
    // Contact point: on the axis, dividing the gap in the ratio of the radii.
    out.leverI = dist * k.ri / (k.ri + k.rj);
    out.leverJ = dist - out.leverI;
    if (b.broken != BondBreakMode::None) {
        out.forceOnJ.setZero();
        out.coupleOnJ.setZero();
        return;
    }
    // Turn the stored vectors with the bond (objectivity): swing from the old to
    // the new axis, then twist by the mean spin about the mid-step axis (using the
    // mid-step axis makes the split second-order accurate in the step's rotation).
    const Vec3 dOld = k.xjPrev - k.xiPrev;
    const Vec3 nOld = dOld * (1.0 / dOld.norm());
    const Vec3 kx = nOld.cross(n);  // sin(theta) x unit rotation axis
    const double cth = nOld.dot(n);
    if (cth > -1.0) {
        const double inv1c = 1.0 / (1.0 + cth);
        b.shearForce = b.shearForce * cth + kx.cross(b.shearForce) + kx * (kx.dot(b.shearForce) * inv1c);
        b.bendMoment = b.bendMoment * cth + kx.cross(b.bendMoment) + kx * (kx.dot(b.bendMoment) * inv1c);
        const double spin = 0.5 * (k.wi + k.wj).dot(nOld + n) * k.dt / std::sqrt(2.0 + 2.0 * cth);
        if (spin != 0.0) {
            b.shearForce = rotateAbout(b.shearForce, n, spin);
            b.bendMoment = rotateAbout(b.bendMoment, n, spin);
        }
    }
    b.shearForce -= b.shearForce.dot(n) * n;
    b.bendMoment -= b.bendMoment.dot(n) * n;

    // Relative velocity of the contact point (xi + leverI n = xj - leverJ n).
    const Vec3 vRel = (k.vj - out.leverJ * k.wj.cross(n)) - (k.vi + out.leverI * k.wi.cross(n));
    const double vn = vRel.dot(n);
    const Vec3 vt = vRel - vn * n;
    const Vec3 wRel = k.wj - k.wi;
    const double wn = wRel.dot(n);
    const Vec3 wt = wRel - wn * n;

    b.normalForce += c.kn * vn * k.dt;  // separating (vn > 0) builds tension (> 0)
    b.shearForce -= (c.kt * k.dt) * vt;
    b.twistMoment -= c.ktw * wn * k.dt;
    b.bendMoment -= (c.kb * k.dt) * wt;

    // sigma >= sigma_max  <=>  |M_t| R_B/(J/2) >= sigma_max - F_n/A (squared when both sides >= 0).
    const double sigmaLeft = c.props.normalStrength_Pa - b.normalForce * c.invArea;
    const double tauLeft = c.props.shearStrength_Pa - std::abs(b.twistMoment) * c.twistFactor;
    const bool normalBreak =
        sigmaLeft <= 0.0 || b.bendMoment.squaredNorm() * (c.bendFactor * c.bendFactor) >= sigmaLeft * sigmaLeft;
    const bool shearBreak =
        tauLeft <= 0.0 || b.shearForce.squaredNorm() * (c.invArea * c.invArea) >= tauLeft * tauLeft;
    if (normalBreak || shearBreak) {
        b.broken = normalBreak ? BondBreakMode::Normal : BondBreakMode::Shear;
        out.justBroke = true;
        out.forceOnJ.setZero();
        out.coupleOnJ.setZero();
        return;
    }

    out.forceOnJ = -b.normalForce * n + b.shearForce;
    out.coupleOnJ = b.twistMoment * n + b.bendMoment;
    if (dampingRatio_ > 0.0) {
        const double m = k.reducedMass, I = k.reducedInertia;
        out.forceOnJ -= 2.0 * dampingRatio_ * (std::sqrt(c.kn * m) * vn * n + std::sqrt(c.kt * m) * vt);
        out.coupleOnJ -= 2.0 * dampingRatio_ * (std::sqrt(c.ktw * I) * wn * n + std::sqrt(c.kb * I) * wt);
    }
}

}  // namespace petiolab::sim
