// Torsion: both ends clamped over the lab's grip length, the upper clamp
// turned about the axis, left-handed (counter-clockwise seen from the turning
// end, positive about +x) or right-handed; the curve is the clamp's torque
// against its angle, as magnitudes. First mode: the torsional one of a
// fixed-fixed shaft, T = 2 L sqrt(mu / (G A)) (shear wave speed sqrt(G /
// rho)). Strain rate: the surface shear strain's, angular rate x r / L.
#include <cmath>
#include <memory>

#include "sim/VirtualTest.h"
#include "sim/protocols/ClampedProtocol.h"

namespace petiolab::sim {

namespace {

class TorsionProtocol final : public ClampedProtocol {
public:
    TestKind kind() const override { return TestKind::Torsion; }
    double freeLength(double length_m, const VirtualTestOptions& o, double) const override {
        return betweenGrips(length_m, o);
    }
    double strainRate(double labRate, double radius_m, double freeLength_m) const override {
        return labRate * radius_m / freeLength_m;
    }
    NaturalMode firstMode(const SpecimenModuli& m, double L) const override {
        return {2.0 * L * std::sqrt(m.massPerLength_kg_per_m / (m.shear_Pa * m.area_m2)),
                "torsional, fixed-fixed shaft between the clamps"};
    }
    void setUp(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions& o, double simSpeed) override {
        holdGrips(world, info, o);
        sign_ = o.direction == TwistDirection::Right ? -1.0 : 1.0;
        world.group(moving_).angularSpeed = sign_ * simSpeed;
    }
    void setLoadingSpeed(DemWorld& world, double speed) const override {
        world.group(moving_).angularSpeed = sign_ * speed;
    }
    double position(const DemWorld& world) const override { return std::abs(world.group(moving_).angle); }
    double load(const DemWorld& world, double& partner) const override {
        partner = sign_ * world.group(fixed_).reactionTorque.x();
        return -sign_ * world.group(moving_).reactionTorque.x();
    }

private:
    double sign_ = 1.0;
};

}  // namespace

std::unique_ptr<Protocol> makeTorsionProtocol() { return std::make_unique<TorsionProtocol>(); }

}  // namespace petiolab::sim
