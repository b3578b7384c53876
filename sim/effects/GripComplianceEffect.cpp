#include "sim/effects/GripComplianceEffect.h"

#include <cmath>

#include "core/Error.h"
#include "core/TestKindTraits.h"

namespace petiolab::sim {

GripComplianceEffect::GripComplianceEffect(double tension_m_per_N, double torsion_rad_per_N_m, double tensionSlip_m,
                                           double torsionSlip_rad)
    : tension_(tension_m_per_N), torsion_(torsion_rad_per_N_m), tensionSlip_(tensionSlip_m), torsionSlip_(torsionSlip_rad) {
    if (!(tension_m_per_N >= 0.0) || !std::isfinite(tension_m_per_N))
        throw Error("grip_compliance: grip_compliance_m_per_N must be zero or positive");
    if (!(torsion_rad_per_N_m >= 0.0) || !std::isfinite(torsion_rad_per_N_m))
        throw Error("grip_compliance: grip_compliance_rad_per_N_m must be zero or positive");
    if (!(tensionSlip_m >= 0.0) || !std::isfinite(tensionSlip_m))
        throw Error("grip_compliance: grip_slip_m must be zero or positive");
    if (!(torsionSlip_rad >= 0.0) || !std::isfinite(torsionSlip_rad))
        throw Error("grip_compliance: grip_slip_rad must be zero or positive");
    if ((tensionSlip_m > 0.0 && tension_m_per_N == 0.0) || (torsionSlip_rad > 0.0 && torsion_rad_per_N_m == 0.0))
        throw Error("grip_compliance: a grip slip needs its grip compliance (the grips seat as their spring takes the load)");
}

void GripComplianceEffect::adjustTest(VirtualTestOptions& o) const {
    // A test held in grips: the axial spring for a force test, the twist
    // spring for an angular one; a test without grips has neither.
    const TestKindTraits& t = traitsOf(o.kind);
    if (!t.gripped) return;
    o.gripCompliance = t.angular ? torsion_ : tension_;
    o.gripSlip = t.angular ? torsionSlip_ : tensionSlip_;
}

}  // namespace petiolab::sim
