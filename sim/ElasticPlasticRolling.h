#pragma once
// Elastic–plastic spring–dashpot rolling resistance (model C of Ai et al. 2011,
// Powder Technol. 206, after Iwashita & Oda 1998): a rolling spring
// k_r = 2.25 k_n mu_r^2 R*^2 whose torque is capped at mu_r R* F_n, plus a
// viscous part eta_r = 2 zeta_r sqrt(I* k_r) while the spring is below the cap.
#include "sim/RollingLaw.h"

namespace petiolab::sim {

class ElasticPlasticRolling final : public RollingLaw {
public:
    explicit ElasticPlasticRolling(double dampingRatio = 0.3) : dampingRatio_(dampingRatio) {}
    std::string name() const override { return "elastic-plastic"; }
    Vec3 torque(const PairCoefficients& c, const ContactKinematics& k, double normalForce, double normalStiffness,
                ContactHistory& h) const override;
    bool needsNormalStiffness() const override { return true; }
    bool keepsHistory() const override { return true; }
    static double rollingStiffness(const PairCoefficients& c, double radius, double normalStiffness);

private:
    double dampingRatio_;
};

}  // namespace petiolab::sim
