#pragma once
// moisture: the bonds' stiffness and strength depend on the specimen's
// moisture content, with an optimum (turgid tissue is stiffest; drier and
// waterlogged tissue softer and weaker):
//     factor = exp(-a ((w - w_opt) / 10 %)^2)
// on every bond stiffness and strength, w the specimen's moisture content as
// the lab recorded it (RunConditions), a the sensitivity per (10 %)^2. Null:
// a = 0. A run whose specimen has no recorded moisture keeps the calibrated
// bonds. A study whose calibrated bonds sit at their mean moisture reads the
// effect as the groups' differences about it: the mean level is the base
// parameters'.
#include "sim/effects/Effect.h"

namespace petiolab::sim {

class MoistureEffect : public Effect {
public:
    MoistureEffect(double sensitivity, double optimumPct, double moisturePct);
    const char* name() const override { return "moisture"; }
    void adjustBond(const BondSite& site, BondProperties& properties) const override;
    double factor() const { return factor_; }

private:
    double factor_ = 1.0;
};

}  // namespace petiolab::sim
