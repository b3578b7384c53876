#include "sim/VirtualTest.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/Error.h"
#include "core/SignificantDigits.h"
#include "core/Units.h"

namespace petiolab::sim {

double VirtualTestOptions::crossheadReading(double x, double y) const {
    // The bit-identical baseline: rigid grips, or bending (no grips), read x itself.
    if (kind == TestKind::Bending || (gripCompliance == 0.0 && gripSlip == 0.0)) return x;
    double reading = x + gripCompliance * y;
    if (gripSlip > 0.0) reading += gripSlip * (1.0 - std::exp(-gripCompliance * std::abs(y) / gripSlip));
    return reading;
}

VirtualTestOptions::LabValue VirtualTestOptions::studyLabSpeed(TestKind k) {
    switch (k) {
        case TestKind::Tension: return {0.05, "mm/s"};
        case TestKind::Torsion: return {360.0, "°/min"};
        case TestKind::Bending: return {5.0, "mm/s"};
    }
    return {0.0, "mm/s"};
}

VirtualTestOptions::LabValue VirtualTestOptions::studyLabEnd(TestKind k) {
    switch (k) {
        case TestKind::Tension: return {3.0, "mm"};
        case TestKind::Torsion: return {90.0, "°"};
        case TestKind::Bending: return {8.0, "mm"};
    }
    return {0.0, "mm"};
}

double VirtualTestOptions::defaultLabRate(TestKind k) {
    const LabValue v = studyLabSpeed(k);
    return parseUnit(v.unit).toSi(v.value);
}

double VirtualTestOptions::defaultEndDisplacement(TestKind k) {
    const LabValue v = studyLabEnd(k);
    return parseUnit(v.unit).toSi(v.value);
}

VirtualTest::VirtualTest(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions options)
    : world_(world), info_(info), o_(options) {
    if (o_.labRate <= 0.0) o_.labRate = VirtualTestOptions::defaultLabRate(o_.kind);
    if (o_.endDisplacement <= 0.0) o_.endDisplacement = VirtualTestOptions::defaultEndDisplacement(o_.kind);
    if (!(o_.speedup > 0.0)) throw Error("the loading speed-up must be positive");
    simSpeed_ = o_.labRate * o_.speedup;
    if (o_.kind == TestKind::Bending) setUpBending();
    else setUpClamps();
    if (!(o_.rampFraction >= 0.0 && o_.rampFraction < 1.0)) throw Error("the speed ramp must be a fraction in [0, 1)");
    const double dt = world_.timeStep();
    const double loadingTime = o_.endDisplacement / simSpeed_;
    rampTime_s_ = o_.rampFraction * loadingTime;
    // The ramp covers half the distance it would at full speed: add that half.
    steps_ = std::max<long>(10, static_cast<long>(std::ceil((loadingTime + 0.5 * rampTime_s_) / dt)));
}

void VirtualTest::setLoadingSpeed(double speed) {
    switch (o_.kind) {
        case TestKind::Tension: world_.group(moving_).velocity = {speed, 0, 0}; break;
        case TestKind::Torsion: world_.group(moving_).angularSpeed = sign_ * speed; break;
        case TestKind::Bending: world_.wall(indenter_).velocity = {0, 0, -speed}; break;
    }
}

void VirtualTestOptions::checkClamps(double length_m) const {
    const double c = clampLengthFor(length_m);
    if (!(c > 0.0) || 2 * c >= length_m)
        throw Error("the grips (" + significantDigits(c * 1e3) + " mm at each end) must be positive and leave a free length on the " +
                    significantDigits(length_m * 1e3) + " mm specimen");
}

void VirtualTest::setUpClamps() {
    const Particles& p = world_.particles();
    const double L = info_.length_m;
    o_.checkClamps(L);
    o_.clampLength_m = o_.clampLengthFor(L);
    KinematicGroup lower, upper;
    lower.name = "lower clamp";
    upper.name = "upper clamp";
    double xl = 0, xu = 0;
    for (int i = 0; i < p.size(); ++i) {
        if (p.group[i] >= 0) continue;
        if (p.x[i].x() < o_.clampLength_m) {
            lower.members.push_back(i);
            xl += p.x[i].x();
        } else if (p.x[i].x() > L - o_.clampLength_m) {
            upper.members.push_back(i);
            xu += p.x[i].x();
        }
    }
    if (lower.members.empty() || upper.members.empty()) throw Error("a clamp holds no spheres: check the clamp length");
    lower.centre0 = {xl / lower.members.size(), 0, 0};
    upper.centre0 = {xu / upper.members.size(), 0, 0};
    lower.axis = upper.axis = {1, 0, 0};
    if (o_.kind == TestKind::Tension) {
        upper.velocity = {simSpeed_, 0, 0};
    } else {
        // Left-handed = counter-clockwise seen from the rotating end = positive about +x.
        sign_ = o_.direction == TwistDirection::Right ? -1.0 : 1.0;
        upper.angularSpeed = sign_ * simSpeed_;
    }
    fixed_ = world_.addGroup(lower);
    moving_ = world_.addGroup(upper);
}

void VirtualTest::setUpBending() {
    const Particles& p = world_.particles();
    const double L = info_.length_m;
    if (!(o_.span_m > 0.0) || o_.span_m >= L) throw Error("the bending span must be positive and shorter than the specimen");
    double zMin = 1e300, zMax = -1e300, yAbs = 0.0;
    for (int i = 0; i < p.size(); ++i) {
        zMin = std::min(zMin, p.x[i].z() - p.radius[i]);
        zMax = std::max(zMax, p.x[i].z() + p.radius[i]);
        yAbs = std::max(yAbs, std::abs(p.x[i].y()) + p.radius[i]);
    }
    const int fixtureMaterial = world_.materials().find("fixture") >= 0 ? world_.materials().find("fixture") : 0;
    const double half = yAbs + 2 * p.maxRadius();
    const Vec3 axis(0, 1, 0);
    auto fixture = [&](const char* name, const Vec3& centre, double radius) {
        if (o_.meshFixtures)
            return Wall::fromMesh(name, centre, meshCylinder(radius, half, axis, o_.meshSegments), fixtureMaterial);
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
    const double x1 = 0.5 * (L - o_.span_m), x2 = 0.5 * (L + o_.span_m);
    support1_ = world_.addWall(fixture("support 1", {x1, 0, touching(x1, o_.supportRadius_m, -1)}, o_.supportRadius_m));
    support2_ = world_.addWall(fixture("support 2", {x2, 0, touching(x2, o_.supportRadius_m, -1)}, o_.supportRadius_m));
    Wall ind = fixture("indenter", {0.5 * L, 0, touching(0.5 * L, o_.indenterRadius_m, +1)}, o_.indenterRadius_m);
    ind.velocity = {0, 0, -simSpeed_};
    indenter_ = world_.addWall(ind);
}

double VirtualTest::measure(double& partner) const {
    switch (o_.kind) {
        case TestKind::Tension:
            partner = world_.group(fixed_).reactionForce.x();
            return -world_.group(moving_).reactionForce.x();
        case TestKind::Torsion:
            partner = sign_ * world_.group(fixed_).reactionTorque.x();
            return -sign_ * world_.group(moving_).reactionTorque.x();
        case TestKind::Bending:
            partner = -(world_.wallReaction(support1_).z() + world_.wallReaction(support2_).z());
            return world_.wallReaction(indenter_).z();
    }
    return 0.0;
}

namespace {

// Least-squares slope of y(x) over the points with x in [a, b].
double slopeOver(const std::vector<double>& x, const std::vector<double>& y, double a, double b) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i] < a || x[i] > b) continue;
        n += 1;
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    const double d = n * sxx - sx * sx;
    return n >= 2 && d > 0 ? (n * sxy - sx * sy) / d : 0.0;
}

}  // namespace

VirtualTestResult VirtualTest::run(Feedback& feedback, const FrameCallback& frames, long frameEvery,
                                   const SampleCallback& onSample) {
    VirtualTestResult r;
    Curve& c = r.curve;
    switch (o_.kind) {
        case TestKind::Tension:
            c.xAxis = {"displacement", Dimension::Length, "mm"};
            c.yAxis = {"force", Dimension::Force, "N"};
            break;
        case TestKind::Torsion:
            c.xAxis = {"angle", Dimension::Angle, "°"};
            c.yAxis = {"torque", Dimension::Torque, "N·mm"};
            break;
        case TestKind::Bending:
            c.xAxis = {"deflection", Dimension::Length, "mm"};
            c.yAxis = {"force", Dimension::Force, "N"};
            break;
    }
    const long every = std::max<long>(1, steps_ / std::max(1, o_.curvePoints));
    auto xNow = [&]() {
        switch (o_.kind) {
            case TestKind::Tension: return world_.group(moving_).displacement.x();
            case TestKind::Torsion: return std::abs(world_.group(moving_).angle);
            case TestKind::Bending: return -world_.wall(indenter_).displacement.z();
        }
        return 0.0;
    };
    auto sample = [&]() {
        double partner = 0;
        const double y = measure(partner);
        c.x.push_back(o_.crossheadReading(xNow(), y));
        c.y.push_back(y);
        r.partner.push_back(partner);
        r.time_s.push_back(world_.time());
        r.kineticEnergy_J.push_back(world_.kineticEnergy());
        r.externalWork_J.push_back(world_.externalWork());
        if (onSample) onSample(world_, c);
    };
    world_.initialize();
    sample();
    int frame = 0;
    if (frames && frameEvery > 0) frames(world_, frame++);
    feedback.setProgress(0.0);
    const double dt = world_.timeStep();
    for (long s = 1; s <= steps_; ++s) {
        // Speed over this step, at its mid time (the half-cosine ramp, then constant).
        const double tMid = (static_cast<double>(s) - 0.5) * dt;
        const double ramp = tMid < rampTime_s_ ? 0.5 * (1.0 - std::cos(std::numbers::pi * tMid / rampTime_s_)) : 1.0;
        setLoadingSpeed(ramp * simSpeed_);
        world_.step();
        if (s % every == 0 || s == steps_) sample();
        if (frames && frameEvery > 0 && s % frameEvery == 0) frames(world_, frame++);
        if (s % 64 == 0) {
            feedback.throwIfCancelled();
            feedback.setProgress(static_cast<double>(s) / steps_);
        }
    }
    feedback.setProgress(1.0);

    // Features of the curve, in lab units in their names.
    const auto peakIt = std::max_element(c.y.begin(), c.y.end());
    const std::size_t ip = static_cast<std::size_t>(peakIt - c.y.begin());
    const double xEnd = c.x.back();
    const double slope = slopeOver(c.x, c.y, 0.02 * xEnd, 0.30 * std::max(c.x[ip], 0.2 * xEnd));
    double energy = 0;
    for (std::size_t i = 1; i < c.x.size(); ++i) energy += 0.5 * (c.y[i] + c.y[i - 1]) * (c.x[i] - c.x[i - 1]);
    if (o_.kind == TestKind::Torsion) {
        r.features["peak_torque_Nmm"] = *peakIt * 1e3;
        r.features["angle_at_peak_deg"] = c.x[ip] * 180.0 / std::numbers::pi;
        r.features["slope_Nmm_per_rad"] = slope * 1e3;
        r.features["energy_mJ"] = energy * 1e3;
    } else {
        r.features["peak_force_N"] = *peakIt;
        r.features[o_.kind == TestKind::Bending ? "deflection_at_peak_mm" : "displacement_at_peak_mm"] = c.x[ip] * 1e3;
        r.features["slope_N_per_mm"] = slope * 1e-3;
        r.features["energy_mJ"] = energy * 1e3;
    }
    int normal = 0, shear = 0;
    for (const auto& e : world_.breakEvents()) (e.mode == BondBreakMode::Normal ? normal : shear)++;
    r.features["broken_bonds_normal"] = normal;
    r.features["broken_bonds_shear"] = shear;
    r.features["broken_bond_fraction"] = world_.bonds().empty() ? 0.0 : double(normal + shear) / world_.bonds().size();

    // Quasi-static check (QuasiStaticCheck.h) where the features are read.
    const double firstBreak = world_.breakEvents().empty() ? -1.0 : world_.breakEvents().front().time_s;
    const QuasiStaticVerdict qs =
        checkQuasiStatic(c.y, r.partner, r.time_s, r.kineticEnergy_J, r.externalWork_J, ip, firstBreak,
                         std::max(rampTime_s_, o_.checkFromPeriods * o_.naturalPeriod_s), o_.naturalPeriod_s > 0.0,
                         o_.quasiStatic);
    const std::size_t checkStart = qs.from, checkEnd = qs.to;
    const double kin = qs.kineticRatio, imbalance = qs.imbalance;
    r.diagnostics["kinetic_to_external_work_ratio"] = kin;
    r.diagnostics["end_force_imbalance_ratio"] = imbalance;
    r.diagnostics["end_force_imbalance_after_first_break_ratio"] = qs.damageImbalance;
    // Dimensioned keys carry their unit (lab units, like the features).
    if (o_.kind == TestKind::Torsion) {
        r.diagnostics["quasi_static_check_from_deg"] = c.x[checkStart] * 180.0 / std::numbers::pi;
        r.diagnostics["quasi_static_check_to_deg"] = c.x[checkEnd - 1] * 180.0 / std::numbers::pi;
    } else {
        r.diagnostics["quasi_static_check_from_mm"] = c.x[checkStart] * 1e3;
        r.diagnostics["quasi_static_check_to_mm"] = c.x[checkEnd - 1] * 1e3;
    }
    r.diagnostics["steps"] = static_cast<double>(steps_);
    r.diagnostics["time_step_s"] = world_.timeStep();
    r.diagnostics["simulated_time_s"] = world_.time();
    const bool angular = o_.kind == TestKind::Torsion;
    r.diagnostics[angular ? "loading_speed_sim_rad_per_s" : "loading_speed_sim_m_per_s"] = simSpeed_;
    r.diagnostics[angular ? "loading_speed_lab_rad_per_s" : "loading_speed_lab_m_per_s"] = o_.labRate;
    r.diagnostics["speedup"] = o_.speedup;
    r.diagnostics["speed_ramp_s"] = rampTime_s_;
    r.quasiStatic = qs.pass;
    if (!r.quasiStatic) r.warnings.push_back(qs.warning);
    return r;
}

}  // namespace petiolab::sim
