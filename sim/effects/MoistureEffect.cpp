#include "sim/effects/MoistureEffect.h"

#include <cmath>

#include "core/Error.h"

namespace petiolab::sim {

MoistureEffect::MoistureEffect(double sensitivity, double optimumPct, double moisturePct) {
    if (!(sensitivity >= 0.0) || !std::isfinite(sensitivity))
        throw Error("moisture: moisture_sensitivity must be zero or positive");
    if (!(optimumPct >= 0.0 && optimumPct <= 100.0)) throw Error("moisture: moisture_optimum_pct must lie in [0, 100]");
    if (moisturePct >= 0.0) {
        const double d = (moisturePct - optimumPct) / 10.0;
        factor_ = std::exp(-sensitivity * d * d);
    }
}

void MoistureEffect::adjustBond(const BondSite&, BondProperties& p) const { scaleBond(p, factor_); }

}  // namespace petiolab::sim
