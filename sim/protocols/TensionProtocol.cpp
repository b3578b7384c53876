// Tension: both ends clamped over the lab's grip length, the upper clamp
// pulled along the axis; the curve is the clamp's force against its travel.
// First mode: the axial one of a fixed-fixed bar between the clamps,
// T = 2 L sqrt(mu / (E A)). Strain rate: speed / free length.
#include <cmath>
#include <memory>

#include "sim/VirtualTest.h"
#include "sim/protocols/ClampedProtocol.h"

namespace petiolab::sim {

namespace {

class TensionProtocol final : public ClampedProtocol {
public:
    TestKind kind() const override { return TestKind::Tension; }
    double freeLength(double length_m, const VirtualTestOptions& o, double) const override {
        return betweenGrips(length_m, o);
    }
    double strainRate(double labRate, double, double freeLength_m) const override { return labRate / freeLength_m; }
    NaturalMode firstMode(const SpecimenModuli& m, double L) const override {
        return {2.0 * L * std::sqrt(m.massPerLength_kg_per_m / (m.youngs_Pa * m.area_m2)),
                "axial, fixed-fixed bar between the clamps"};
    }
    void setUp(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions& o, double simSpeed) override {
        holdGrips(world, info, o);
        world.group(moving_).velocity = {simSpeed, 0, 0};
    }
    void setLoadingSpeed(DemWorld& world, double speed) const override { world.group(moving_).velocity = {speed, 0, 0}; }
    double position(const DemWorld& world) const override { return world.group(moving_).displacement.x(); }
    double load(const DemWorld& world, double& partner) const override {
        partner = world.group(fixed_).reactionForce.x();
        return -world.group(moving_).reactionForce.x();
    }
};

}  // namespace

std::unique_ptr<Protocol> makeTensionProtocol() { return std::make_unique<TensionProtocol>(); }

}  // namespace petiolab::sim
