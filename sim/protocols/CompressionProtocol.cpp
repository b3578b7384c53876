// Uniaxial compression of a short cylinder between two rigid platens, the
// upper one driven down the axis; the curve is the platen's force against
// its travel, both positive in compression. The study measured Poisson's
// ratio this way (3 mm/min to 5 mm), so the run also measures the lateral
// strain at mid-height and reports poisson_ratio = -d(eps_lateral) /
// d(eps_axial) over the curve's linear window.
//
// The platens hold the end layer of spheres (those within one sphere
// diameter of each end), with no slip: a dry platen's friction. The ends
// therefore cannot spread; at L/D = 2 the restraint has decayed at
// mid-height (Saint-Venant), where the lateral strain is read: the middle
// third of the length. The free length is the spacing of the two held
// layers, L - d. First mode: axial, fixed-fixed bar, as in tension.
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/Error.h"
#include "core/SignificantDigits.h"
#include "sim/LeastSquaresSlope.h"
#include "sim/VirtualTest.h"
#include "sim/protocols/ClampedProtocol.h"

namespace petiolab::sim {

namespace {

class CompressionProtocol final : public ClampedProtocol {
public:
    TestKind kind() const override { return TestKind::Compression; }
    double freeLength(double length_m, const VirtualTestOptions&, double diameter_m) const override {
        if (!(length_m > 3.0 * diameter_m))
            throw Error("the compression specimen (" + significantDigits(length_m * 1e3) +
                        " mm) must be longer than three sphere diameters (" + significantDigits(3e3 * diameter_m) +
                        " mm): the platens hold one layer at each end");
        return length_m - diameter_m;
    }
    double strainRate(double labRate, double, double freeLength_m) const override { return labRate / freeLength_m; }
    NaturalMode firstMode(const SpecimenModuli& m, double L) const override {
        return {2.0 * L * std::sqrt(m.massPerLength_kg_per_m / (m.youngs_Pa * m.area_m2)),
                "axial, fixed-fixed bar between the platens"};
    }
    void setUp(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions& o, double simSpeed) override;
    void setLoadingSpeed(DemWorld& world, double speed) const override { world.group(moving_).velocity = {-speed, 0, 0}; }
    double position(const DemWorld& world) const override { return -world.group(moving_).displacement.x(); }
    double load(const DemWorld& world, double& partner) const override {
        partner = -world.group(fixed_).reactionForce.x();
        return world.group(moving_).reactionForce.x();
    }
    void recordSample(const DemWorld& world) override;
    void addFeatures(const std::vector<double>& curveX, double from, double to,
                     std::map<std::string, double>& features) const override;
    void addDiagnostics(std::map<std::string, double>& d) const override {
        d["platen_spacing_mm"] = spacing_m_ * 1e3;
        d["lateral_strain_spheres"] = static_cast<double>(middle_.size());
    }

private:
    double spacing_m_ = 0.0;
    std::vector<int> middle_;                // the spheres of the middle third
    std::vector<double> y0_, z0_;            // their lateral positions at the start, about their centroid
    double sumR0sq_ = 0.0;
    std::vector<double> axial_, lateral_;    // per curve sample
};

void CompressionProtocol::setUp(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions& o, double simSpeed) {
    const Particles& p = world.particles();
    const double d = 2.0 * p.maxRadius();
    freeLength(info.length_m, o, d);  // the length's own check
    holdEnds(world, info, d);
    world.group(moving_).velocity = {-simSpeed, 0, 0};
    spacing_m_ = clampSpacing(world);
    const double L = info.length_m;
    double cy = 0.0, cz = 0.0;
    for (int i = 0; i < p.size(); ++i)
        if (p.group[i] < 0 && std::abs(p.x[i].x() - 0.5 * L) < L / 6.0) {
            middle_.push_back(i);
            cy += p.x[i].y();
            cz += p.x[i].z();
        }
    if (middle_.empty()) throw Error("the compression specimen has no spheres at mid-height");
    cy /= middle_.size();
    cz /= middle_.size();
    for (int i : middle_) {
        y0_.push_back(p.x[i].y() - cy);
        z0_.push_back(p.x[i].z() - cz);
        sumR0sq_ += y0_.back() * y0_.back() + z0_.back() * z0_.back();
    }
}

void CompressionProtocol::recordSample(const DemWorld& world) {
    // The uniform lateral dilation that best maps the start onto now (least
    // squares, about the current centroid, so a sideways drift is not read
    // as strain): eps = sum p0 . (p - p0) / sum |p0|^2.
    const Particles& p = world.particles();
    double cy = 0.0, cz = 0.0;
    for (int i : middle_) cy += p.x[i].y(), cz += p.x[i].z();
    cy /= middle_.size();
    cz /= middle_.size();
    double num = 0.0;
    for (std::size_t k = 0; k < middle_.size(); ++k) {
        const int i = middle_[k];
        num += y0_[k] * (p.x[i].y() - cy - y0_[k]) + z0_[k] * (p.x[i].z() - cz - z0_[k]);
    }
    lateral_.push_back(sumR0sq_ > 0.0 ? num / sumR0sq_ : 0.0);
    axial_.push_back(spacing_m_ > 0.0 ? position(world) / spacing_m_ : 0.0);
}

void CompressionProtocol::addFeatures(const std::vector<double>& curveX, double from, double to,
                                      std::map<std::string, double>& features) const {
    // Least-squares slope of the lateral on the axial strain (compression
    // positive, so a spreading specimen has a positive lateral strain and
    // nu = its slope).
    const auto nu = leastSquaresSlope(axial_, lateral_, [&](std::size_t k) {
        return k < curveX.size() && !(curveX[k] < from || curveX[k] > to);
    });
    if (nu) features["poisson_ratio"] = *nu;
}

}  // namespace

std::unique_ptr<Protocol> makeCompressionProtocol() { return std::make_unique<CompressionProtocol>(); }

}  // namespace petiolab::sim
