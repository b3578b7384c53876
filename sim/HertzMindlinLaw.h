#pragma once
// Hertz–Mindlin (no slip), the model of the study and of EDEM:
//   F_n = 4/3 E* sqrt(R*) d^(3/2),  S_n = 2 E* sqrt(R* d)         (Johnson 1985, ch. 4)
//   S_t = 8 G* sqrt(R* d), incremental tangential spring, Coulomb cap mu F_n (Mindlin 1949)
//   damping F_n^d = 2 sqrt(5/6) beta sqrt(S_n m*) v_n, F_t^d likewise with S_t,
//   beta = ln e / sqrt(ln^2 e + pi^2) (Tsuji, Tanaka & Ishida 1992, Powder Technol. 71).
// evaluate() is inline and the class final, so the world's contact loop calls it
// without a virtual call; sqrt(S_t m*) is sqrt(S_n m*) times the per-pair constant
// sqrt(4 G*/E*), and the Coulomb test compares squares.
#include <algorithm>
#include <cmath>

#include "sim/ContactLaw.h"

namespace petiolab::sim {

class HertzMindlinLaw final : public ContactLaw {
public:
    std::string name() const override { return "hertz-mindlin"; }
    void evaluate(const PairCoefficients& c, const ContactKinematics& k, ContactHistory& h,
                  ContactResponse& out) const override {
        apply(c, k, h, out);
    }
    double storedEnergy(const PairCoefficients& c, double overlap, double radius,
                        const ContactHistory& h) const override;
    double normalStiffness(const PairCoefficients& c, double overlap, double radius) const override {
        return 2.0 * c.effectiveYoungs_Pa * std::sqrt(radius * std::max(overlap, 0.0));
    }

    [[gnu::always_inline]] static inline void apply(const PairCoefficients& c, const ContactKinematics& k, ContactHistory& h,
                             ContactResponse& out);
};

inline void HertzMindlinLaw::apply(const PairCoefficients& c, const ContactKinematics& k, ContactHistory& h,
                                   ContactResponse& out) {
    constexpr double kSqrt56 = 0.91287092917527685576;  // sqrt(5/6)
    const double sqrtRd = std::sqrt(k.radius * k.overlap);
    const double sn = 2.0 * c.effectiveYoungs_Pa * sqrtRd;
    const double st = 8.0 * c.effectiveShear_Pa * sqrtRd;
    const double fnElastic = (4.0 / 3.0) * c.effectiveYoungs_Pa * sqrtRd * k.overlap;
    const double vn = k.relVelocity.dot(k.normal);  // > 0: separating
    // beta <= 0, so the damping terms oppose the relative velocity.
    const double dampRoot = 2.0 * kSqrt56 * c.beta * std::sqrt(sn * k.mass);  // x v_n
    // The total may turn slightly attractive at the very end of unloading; EDEM and
    // the Tsuji mapping both keep it, and so does the restitution it delivers.
    const double fn = fnElastic + dampRoot * vn;

    const Vec3 vt = k.relVelocity - vn * k.normal;
    projectOntoTangentPlane(h.shear, k.normal);
    h.shear -= (st * k.dt) * vt;
    Vec3 ft = h.shear + (dampRoot * c.shearToNormalStiffnessRoot) * vt;
    const double limit = c.friction * std::max(fnElastic, 0.0);
    const double ft2 = ft.squaredNorm();
    if (ft2 > limit * limit) {
        // Sliding: the spring holds exactly the Coulomb force, no tangential damping.
        const double spring2 = h.shear.squaredNorm();
        if (spring2 > 0.0) {
            h.shear *= limit / std::sqrt(spring2);
            ft = h.shear;
        } else {
            h.shear.setZero();
            ft *= limit / std::sqrt(ft2);
        }
    }
    out.force = fn * k.normal + ft;
    out.normalForce = std::max(fnElastic, 0.0);
}

}  // namespace petiolab::sim
