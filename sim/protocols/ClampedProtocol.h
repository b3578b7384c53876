#pragma once
// The tests that hold the specimen's two ends in rigid fixtures (kinematic
// sphere groups): the lower one fixed, the upper one driven. Tension and
// torsion clamp the lab's grip length; compression's platens hold the end
// layer of spheres.
#include "sim/protocols/Protocol.h"

namespace petiolab::sim {

class ClampedProtocol : public Protocol {
protected:
    // Groups the spheres within `clamp_m` of each end; throws when either is empty.
    void holdEnds(DemWorld& world, const SpecimenInfo& info, double clamp_m);
    // The lab's grips (tension, torsion): the length between them, and the
    // clamps over them (sets o.clampLength_m); both throw when the grips
    // leave no free length.
    static double betweenGrips(double length_m, const VirtualTestOptions& o);
    void holdGrips(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions& o);
    // The distance between the two groups' centroids along the axis (m).
    double clampSpacing(const DemWorld& world) const;
    int fixed_ = -1, moving_ = -1;
};

}  // namespace petiolab::sim
