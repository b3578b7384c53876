#pragma once
// helical_fibres: fibres wound in a helix at angle a to the specimen's axis
// (left-handed), stiff and strong when stretched, buckling (no gain) when
// compressed. A bond carries them in proportion to its alignment with the
// local fibre direction t = cos a e_x + sin a e_theta (e_theta about +x):
// its normal stiffness and strength grow by g cos^2(bond, t) where the test
// stretches the fibres, and not where it compresses them:
//  - tension stretches them everywhere;
//  - torsion to the left (the virtual test's positive twist of its far grip)
//    stretches a left-handed helix, to the right compresses it, so left and
//    right torsion differ;
//  - three-point bending stretches them below the neutral axis (z < 0, the
//    indenter pushing from above).
// A fixed loading state per test is the linear picture of a bimodular
// fibre: it holds while the loading does not reverse, as in these tests.
// Null: g = 0.
#include "core/Specimen.h"
#include "sim/effects/Effect.h"

namespace petiolab::sim {

class HelicalFibresEffect : public Effect {
public:
    HelicalFibresEffect(double gain, double angleDeg, const RunConditions& conditions);
    const char* name() const override { return "helical_fibres"; }
    void adjustBond(const BondSite& site, BondProperties& properties) const override;

private:
    double gain_;
    double cosAngle_, sinAngle_;
    TestKind kind_;
    TwistDirection direction_;
};

}  // namespace petiolab::sim
