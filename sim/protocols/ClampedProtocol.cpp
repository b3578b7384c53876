#include "sim/protocols/ClampedProtocol.h"

#include "core/Error.h"
#include "sim/VirtualTest.h"

namespace petiolab::sim {

void ClampedProtocol::holdEnds(DemWorld& world, const SpecimenInfo& info, double clamp_m) {
    const Particles& p = world.particles();
    const double L = info.length_m;
    KinematicGroup lower, upper;
    lower.name = "lower clamp";
    upper.name = "upper clamp";
    double xl = 0, xu = 0;
    for (int i = 0; i < p.size(); ++i) {
        if (p.group[i] >= 0) continue;
        if (p.x[i].x() < clamp_m) {
            lower.members.push_back(i);
            xl += p.x[i].x();
        } else if (p.x[i].x() > L - clamp_m) {
            upper.members.push_back(i);
            xu += p.x[i].x();
        }
    }
    if (lower.members.empty() || upper.members.empty()) throw Error("a clamp holds no spheres: check the clamp length");
    lower.centre0 = {xl / lower.members.size(), 0, 0};
    upper.centre0 = {xu / upper.members.size(), 0, 0};
    lower.axis = upper.axis = {1, 0, 0};
    fixed_ = world.addGroup(lower);
    moving_ = world.addGroup(upper);
}

double ClampedProtocol::betweenGrips(double length_m, const VirtualTestOptions& o) {
    o.checkClamps(length_m);
    return length_m - 2.0 * o.clampLengthFor(length_m);
}

void ClampedProtocol::holdGrips(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions& o) {
    o.checkClamps(info.length_m);
    o.clampLength_m = o.clampLengthFor(info.length_m);
    holdEnds(world, info, o.clampLength_m);
}

double ClampedProtocol::clampSpacing(const DemWorld& world) const {
    return world.group(moving_).centre0.x() - world.group(fixed_).centre0.x();
}

}  // namespace petiolab::sim
