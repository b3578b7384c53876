#include "sim/VirtualTest.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/Error.h"
#include "core/SignificantDigits.h"
#include "sim/LeastSquaresSlope.h"

namespace petiolab::sim {

double VirtualTestOptions::crossheadReading(double x, double y) const {
    // The bit-identical baseline: rigid grips, or a test without grips, read x itself.
    if (!traitsOf(kind).gripped || (gripCompliance == 0.0 && gripSlip == 0.0)) return x;
    double reading = x + gripCompliance * y;
    if (gripSlip > 0.0) reading += gripSlip * (1.0 - std::exp(-gripCompliance * std::abs(y) / gripSlip));
    return reading;
}

double VirtualTestOptions::defaultLabRate(TestKind k) { return traitsOf(k).studySpeed.si(); }

double VirtualTestOptions::defaultEndDisplacement(TestKind k) { return traitsOf(k).studyEnd.si(); }

VirtualTest::VirtualTest(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions options)
    : world_(world), info_(info), o_(options), protocol_(makeProtocol(options.kind)) {
    if (o_.labRate <= 0.0) o_.labRate = VirtualTestOptions::defaultLabRate(o_.kind);
    if (o_.endDisplacement <= 0.0) o_.endDisplacement = VirtualTestOptions::defaultEndDisplacement(o_.kind);
    if (!(o_.speedup > 0.0)) throw Error("the loading speed-up must be positive");
    simSpeed_ = o_.labRate * o_.speedup;
    protocol_->setUp(world_, info_, o_, simSpeed_);
    if (!(o_.rampFraction >= 0.0 && o_.rampFraction < 1.0)) throw Error("the speed ramp must be a fraction in [0, 1)");
    const double dt = world_.timeStep();
    const double loadingTime = o_.endDisplacement / simSpeed_;
    rampTime_s_ = o_.rampFraction * loadingTime;
    // The ramp covers half the distance it would at full speed: add that half.
    steps_ = std::max<long>(10, static_cast<long>(std::ceil((loadingTime + 0.5 * rampTime_s_) / dt)));
}

void VirtualTestOptions::checkClamps(double length_m) const {
    const double c = clampLengthFor(length_m);
    if (!(c > 0.0) || 2 * c >= length_m)
        throw Error("the grips (" + significantDigits(c * 1e3) + " mm at each end) must be positive and leave a free length on the " +
                    significantDigits(length_m * 1e3) + " mm specimen");
}

namespace {

// Least-squares slope of y(x) over the points with x in [a, b]; 0 without two.
double slopeOver(const std::vector<double>& x, const std::vector<double>& y, double a, double b) {
    return leastSquaresSlope(x, y, [&](std::size_t i) { return !(x[i] < a || x[i] > b); }).value_or(0.0);
}

}  // namespace

VirtualTestResult VirtualTest::run(Feedback& feedback, const FrameCallback& frames, long frameEvery,
                                   const SampleCallback& onSample) {
    VirtualTestResult r;
    Curve& c = r.curve;
    const TestKindTraits& kind = protocol_->traits();
    c.xAxis = kind.x;
    c.yAxis = kind.y;
    const long every = std::max<long>(1, steps_ / std::max(1, o_.curvePoints));
    auto sample = [&]() {
        double partner = 0;
        const double y = protocol_->load(world_, partner);
        c.x.push_back(o_.crossheadReading(protocol_->position(world_), y));
        protocol_->recordSample(world_);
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
        protocol_->setLoadingSpeed(world_, ramp * simSpeed_);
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
    const double windowFrom = 0.02 * xEnd, windowTo = 0.30 * std::max(c.x[ip], 0.2 * xEnd);
    const double slope = slopeOver(c.x, c.y, windowFrom, windowTo);
    double energy = 0;
    for (std::size_t i = 1; i < c.x.size(); ++i) energy += 0.5 * (c.y[i] + c.y[i - 1]) * (c.x[i] - c.x[i - 1]);
    if (kind.angular) {
        r.features["peak_torque_Nmm"] = *peakIt * 1e3;
        r.features["angle_at_peak_deg"] = c.x[ip] * 180.0 / std::numbers::pi;
        r.features["slope_Nmm_per_rad"] = slope * 1e3;
        r.features["energy_mJ"] = energy * 1e3;
    } else {
        r.features["peak_force_N"] = *peakIt;
        r.features[kind.x.quantity + "_at_peak_mm"] = c.x[ip] * 1e3;
        r.features["slope_N_per_mm"] = slope * 1e-3;
        r.features["energy_mJ"] = energy * 1e3;
    }
    protocol_->addFeatures(c.x, windowFrom, windowTo, r.features);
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
    if (kind.angular) {
        r.diagnostics["quasi_static_check_from_deg"] = c.x[checkStart] * 180.0 / std::numbers::pi;
        r.diagnostics["quasi_static_check_to_deg"] = c.x[checkEnd - 1] * 180.0 / std::numbers::pi;
    } else {
        r.diagnostics["quasi_static_check_from_mm"] = c.x[checkStart] * 1e3;
        r.diagnostics["quasi_static_check_to_mm"] = c.x[checkEnd - 1] * 1e3;
    }
    r.diagnostics["steps"] = static_cast<double>(steps_);
    r.diagnostics["time_step_s"] = world_.timeStep();
    r.diagnostics["simulated_time_s"] = world_.time();
    const bool angular = kind.angular;
    r.diagnostics[angular ? "loading_speed_sim_rad_per_s" : "loading_speed_sim_m_per_s"] = simSpeed_;
    r.diagnostics[angular ? "loading_speed_lab_rad_per_s" : "loading_speed_lab_m_per_s"] = o_.labRate;
    r.diagnostics["speedup"] = o_.speedup;
    r.diagnostics["speed_ramp_s"] = rampTime_s_;
    protocol_->addDiagnostics(r.diagnostics);
    r.quasiStatic = qs.pass;
    if (!r.quasiStatic) r.warnings.push_back(qs.warning);
    return r;
}

}  // namespace petiolab::sim
