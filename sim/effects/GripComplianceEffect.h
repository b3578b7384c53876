#pragma once
// grip_compliance: the clamps give. A spring in series behind the crosshead,
// so the lab's displacement (crosshead travel) is the specimen's plus the load
// times the grips' compliance: a lower apparent stiffness in tension and
// torsion, none in three-point bending (no grips). And slip as the grips
// seat: the specimen's end slides by s(F) = d (1 - exp(-c F / d)), twice the
// compliance at small loads, levelling off at d (VirtualTestOptions::
// gripSlip): a toe in the clamped tests. A slip needs a compliance (it
// seats over the loads the grips' own spring takes up). Null: all 0.
#include "sim/effects/Effect.h"

namespace petiolab::sim {

class GripComplianceEffect : public Effect {
public:
    GripComplianceEffect(double tension_m_per_N, double torsion_rad_per_N_m, double tensionSlip_m = 0.0,
                         double torsionSlip_rad = 0.0);
    const char* name() const override { return "grip_compliance"; }
    void adjustTest(VirtualTestOptions& options) const override;

private:
    double tension_;
    double torsion_;
    double tensionSlip_;
    double torsionSlip_;
};

}  // namespace petiolab::sim
