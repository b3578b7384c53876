#include "sim/effects/RateEffect.h"

#include <cmath>

#include "core/Error.h"

namespace petiolab::sim {

RateEffect::RateEffect(double exponent, double reference_per_s, double labStrainRate_per_s) {
    if (!(exponent >= 0.0) || !std::isfinite(exponent)) throw Error("rate: rate_exponent must be zero or positive");
    if (!(reference_per_s > 0.0) || !std::isfinite(reference_per_s))
        throw Error("rate: rate_reference_per_s must be positive");
    if (labStrainRate_per_s > 0.0) factor_ = std::pow(labStrainRate_per_s / reference_per_s, exponent);
}

void RateEffect::adjustBond(const BondSite&, BondProperties& p) const { scaleBond(p, factor_); }

}  // namespace petiolab::sim
