#pragma once
// Linear spring–dashpot (Cundall & Strack 1979) with a Coulomb-capped
// tangential spring: F_n = k_n d + 2 beta sqrt(k_n m*) v_n. For this law the
// beta mapping is exact: e = exp(-pi zeta / sqrt(1 - zeta^2)), zeta = -beta.
// k_n, k_t come from the pair coefficients (MaterialTable::setLinearStiffness).
#include "sim/ContactLaw.h"

namespace petiolab::sim {

class LinearSpringDashpotLaw final : public ContactLaw {
public:
    std::string name() const override { return "linear-spring-dashpot"; }
    void evaluate(const PairCoefficients& c, const ContactKinematics& k, ContactHistory& h,
                  ContactResponse& out) const override;
    double storedEnergy(const PairCoefficients& c, double overlap, double radius,
                        const ContactHistory& h) const override;
    double normalStiffness(const PairCoefficients& c, double overlap, double radius) const override;
};

}  // namespace petiolab::sim
