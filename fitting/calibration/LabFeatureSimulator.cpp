#include "fitting/calibration/LabFeatureSimulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/Error.h"
#include "core/SignificantDigits.h"
#include "core/TestKindTraits.h"
#include "fitting/curves/CurveAnalysis.h"

namespace petiolab::fitting {

namespace {

// The load at the knee as a fraction of the peak: 1 for a curve linear up to
// its break, lower the earlier it bends.
double kneeFraction(const CurveFeatures& c) { return c.peakY > 0 ? c.kneeY / c.peakY : 0.0; }

}  // namespace

std::map<std::string, double> labFeatureValues(const ForceFeatures& t) {
    const double slope = std::abs(t.stiffness_N_per_m()) * 1e-3;
    return {{"peak_force_N", std::abs(t.peakForce_N())},
            {"slope_N_per_mm", slope},
            {"stiffness_N_per_mm", slope},
            {"displacement_at_peak_mm", std::abs(t.displacementAtPeak_m()) * 1e3},
            {"energy_mJ", std::abs(t.workToPeak_J()) * 1e3},
            {"toe_mm", t.curve.toe() * 1e3},
            {"knee_fraction", kneeFraction(t.curve)},
            {"post_peak_energy_mJ", t.curve.workAfterPeak * 1e3}};
}

std::map<std::string, double> labFeatureValues(const TorsionFeatures& t) {
    return {{"peak_torque_Nmm", std::abs(t.peakTorque_Nm()) * 1e3},
            {"slope_Nmm_per_rad", std::abs(t.slope_Nm_per_rad()) * 1e3},
            {"angle_at_peak_deg", std::abs(t.angleAtPeak_rad()) * 180.0 / std::numbers::pi},
            {"energy_mJ", std::abs(t.curve.workToPeak) * 1e3},
            {"toe_deg", t.curve.toe() * 180.0 / std::numbers::pi},
            {"knee_fraction", kneeFraction(t.curve)},
            {"post_peak_energy_mJ", t.curve.workAfterPeak * 1e3}};
}

bool peaksAtItsEnd(const CurveFeatures& c) {
    if (c.failure || c.points == 0) return false;
    const std::size_t tail = std::max<std::size_t>(3, c.points / 50);
    return c.peakIndex + tail >= c.points;
}

bool addLabFeatures(SimulationResult& result, const SimulationRequest& request, std::string* why,
                    CurveFeatures* analysed) {
    const Curve& c = result.curve;
    if (c.x.size() < 5 || c.x.size() != c.y.size()) {
        if (why) *why = "the simulated curve has fewer than 5 points";
        return false;
    }
    CurveAnalysisOptions o;
    o.fitModels = false;  // only the features are compared; the model fits cost time
    auto& f = result.features;
    try {
        if (traitsOf(request.protocol.kind).angular) {
            const TorsionFeatures t = analyseTorsion(c, o);
            if (analysed) *analysed = t.curve;
            for (const auto& [name, value] : labFeatureValues(t)) f[name] = value;
            const double r = request.specimen.radius_m;
            if (r > 0.0 && request.specimen.sectionPolygon_m.empty()) {
                const auto g = result.diagnostics.find(SimulationKey::GaugeLength_mm);
                const double L = g != result.diagnostics.end() && g->second > 0 ? g->second * 1e-3
                                                                                  : request.specimen.length_m;
                const double J = std::numbers::pi * std::pow(r, 4) / 2.0;
                f["G_MPa"] = std::abs(t.slope_Nm_per_rad()) * L / J * 1e-6;
            }
        } else {
            const ForceFeatures t = analyseForce(c, request.protocol.kind, o);
            if (analysed) *analysed = t.curve;
            for (const auto& [name, value] : labFeatureValues(t)) f[name] = value;
        }
    } catch (const Error& e) {
        if (why) *why = e.message();
        return false;
    }
    return true;
}

SimulationResult LabFeatureSimulator::run(const SimulationRequest& request, Feedback& feedback) {
    SimulationResult r = inner_->run(request, feedback);
    SimulationRequest q = request;
    const double asked = request.protocol.endDisplacement;
    const double cap = asked * request.protocol.extendUntilPeak;
    for (;;) {
        if (!r.quasiStatic) return r;  // inertia's curve: no features to read (Simulator.h)
        std::string why;
        CurveFeatures phases;
        if (!addLabFeatures(r, q, &why, &phases)) {
            if (!r.curve.x.empty()) {
                r.warnings.push_back("the lab's curve analysis could not read the simulated curve (" + why +
                                     "); the solver's own features are used");
                feedback.warning(r.warnings.back());
            }
            return r;
        }
        if (q.protocol.endDisplacement > asked) r.diagnostics[SimulationKey::ExtendedEnd] = q.protocol.endDisplacement / asked;
        if (!(asked > 0.0) || !(cap > asked) || !peaksAtItsEnd(phases)) return r;
        const double reached = q.protocol.endDisplacement;
        if (reached >= cap * (1.0 - 1e-9)) {
            r.warnings.push_back("the simulated curve still rose at its end, " + significantDigits(request.protocol.extendUntilPeak) +
                                 " times the planned extent: its peak is a lower bound");
            feedback.warning(r.warnings.back());
            return r;
        }
        q.protocol.endDisplacement = std::min(cap, 1.5 * reached);
        feedback.message("the simulated curve peaks at its end; run again " +
                         significantDigits(q.protocol.endDisplacement / asked) + " times as far");
        SimulationResult longer = inner_->run(q, feedback);
        // A simulator that ignores the extent gives the same curve again: keep the first.
        if (longer.curve.x.size() < 2 || std::abs(longer.curve.x.back()) <= std::abs(r.curve.x.back()) * (1.0 + 1e-9)) return r;
        r = std::move(longer);
    }
}

}  // namespace petiolab::fitting
