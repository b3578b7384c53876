// Three-point bending: two cylindrical supports under the specimen, a
// cylindrical indenter pressed down at mid-span (analytic walls, or faceted
// meshes with VirtualTestOptions::meshFixtures); the curve is the indenter's
// force against its travel. First mode: a simply supported beam's,
// T = (2 / pi) S^2 sqrt(mu / (E I)). Strain rate: the outer fibre's,
// eps = 6 d delta / S^2 with depth d = 2 r, so 12 r x rate / S^2.
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/Error.h"
#include "sim/VirtualTest.h"
#include "sim/protocols/Protocol.h"

namespace petiolab::sim {

namespace {

class BendingProtocol final : public Protocol {
public:
    TestKind kind() const override { return TestKind::Bending; }
    double freeLength(double length_m, const VirtualTestOptions& o, double) const override {
        if (!(o.span_m > 0.0) || o.span_m >= length_m)
            throw Error("the bending span must be positive and shorter than the specimen");
        return o.span_m;
    }
    double strainRate(double labRate, double radius_m, double span_m) const override {
        return 12.0 * radius_m * labRate / (span_m * span_m);
    }
    NaturalMode firstMode(const SpecimenModuli& m, double S) const override {
        return {2.0 / std::numbers::pi * S * S *
                    std::sqrt(m.massPerLength_kg_per_m / (m.youngs_Pa * std::max(m.secondMoment_m4, 1e-30))),
                "first bending mode, simply supported span"};
    }
    void setUp(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions& o, double simSpeed) override;
    void setLoadingSpeed(DemWorld& world, double speed) const override { world.wall(indenter_).velocity = {0, 0, -speed}; }
    double position(const DemWorld& world) const override { return -world.wall(indenter_).displacement.z(); }
    double load(const DemWorld& world, double& partner) const override {
        partner = -(world.wallReaction(support1_).z() + world.wallReaction(support2_).z());
        return world.wallReaction(indenter_).z();
    }

private:
    int indenter_ = -1, support1_ = -1, support2_ = -1;
};

void BendingProtocol::setUp(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions& o, double simSpeed) {
    const Particles& p = world.particles();
    const double L = info.length_m;
    freeLength(L, o, 0.0);  // the span's own check
    double zMin = 1e300, zMax = -1e300, yAbs = 0.0;
    for (int i = 0; i < p.size(); ++i) {
        zMin = std::min(zMin, p.x[i].z() - p.radius[i]);
        zMax = std::max(zMax, p.x[i].z() + p.radius[i]);
        yAbs = std::max(yAbs, std::abs(p.x[i].y()) + p.radius[i]);
    }
    const int fixtureMaterial = world.materials().find("fixture") >= 0 ? world.materials().find("fixture") : 0;
    const double half = yAbs + 2 * p.maxRadius();
    const Vec3 axis(0, 1, 0);
    auto fixture = [&](const char* name, const Vec3& centre, double radius) {
        if (o.meshFixtures)
            return Wall::fromMesh(name, centre, meshCylinder(radius, half, axis, o.meshSegments), fixtureMaterial);
        return Wall::cylinder(name, centre, axis, radius, half, fixtureMaterial);
    };
    // Each roller starts touching the specimen where it stands, not its
    // highest or lowest sphere anywhere: a packed surface is rough by a
    // sphere's radius, and a gap under the indenter or over a support would
    // read as travel without load, a toe the lab (zeroed at contact) never
    // records. The height of a roller of radius R at x = xc (axis y) that
    // first touches the spheres from above (side +1) or below (-1).
    auto touching = [&](double xc, double R, int side) {
        double best = side > 0 ? -1e300 : 1e300;
        for (int i = 0; i < p.size(); ++i) {
            const double reach = R + p.radius[i], dx = p.x[i].x() - xc;
            if (std::abs(dx) >= reach) continue;
            const double z = p.x[i].z() + side * std::sqrt(reach * reach - dx * dx);
            best = side > 0 ? std::max(best, z) : std::min(best, z);
        }
        if (std::abs(best) > 1e299) best = side > 0 ? zMax + R : zMin - R;  // nothing within reach (cannot happen on a bar)
        return best;
    };
    const double x1 = 0.5 * (L - o.span_m), x2 = 0.5 * (L + o.span_m);
    support1_ = world.addWall(fixture("support 1", {x1, 0, touching(x1, o.supportRadius_m, -1)}, o.supportRadius_m));
    support2_ = world.addWall(fixture("support 2", {x2, 0, touching(x2, o.supportRadius_m, -1)}, o.supportRadius_m));
    Wall ind = fixture("indenter", {0.5 * L, 0, touching(0.5 * L, o.indenterRadius_m, +1)}, o.indenterRadius_m);
    ind.velocity = {0, 0, -simSpeed};
    indenter_ = world.addWall(ind);
}

}  // namespace

std::unique_ptr<Protocol> makeBendingProtocol() { return std::make_unique<BendingProtocol>(); }

}  // namespace petiolab::sim
