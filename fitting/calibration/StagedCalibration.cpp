#include "fitting/calibration/StagedCalibration.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.h"
#include "core/TestKindTraits.h"

namespace petiolab::fitting {

namespace {

constexpr int kFinalConfirmationStage = 9;  // runSeed stage id (5, 6 validation; 11-14, 21-24 the stages)
constexpr int kStrengthProbeStage = 8;

std::string joined(const std::vector<CalibrationFactor>& factors) {
    std::string s;
    for (const auto& f : factors) s += (s.empty() ? "" : ", ") + f.name;
    return s;
}

// Probes every peak target's test at `current`; a test that broke no bond
// moves the strength it loads (see StagedCalibrationParams).
void probeStrengths(RunPool& pool, const StagedCalibrationParams& params, ParameterSet& current,
                    std::vector<CalibrationFactor>& factors, std::vector<std::string>& notes, Feedback& feedback) {
    if (params.normalStrength.empty() && params.shearStrength.empty()) return;
    std::vector<CalibrationTarget> peaks;
    for (const auto& t : params.targets)
        if (t.feature.rfind("peak_", 0) == 0) peaks.push_back(t);
    if (peaks.empty()) return;
    std::vector<SimulationResult> runs;
    const CalibrationStage probe = runAt(pool, current, peaks, params.engine.preset, 1, params.engine.seed,
                                         kStrengthProbeStage, feedback, &runs, true);
    std::map<std::string, double> wanted;  // strength name -> the lowest value a test asks for
    std::vector<std::string> tests;
    for (const auto& t : peaks)
        if (std::find(tests.begin(), tests.end(), t.test) == tests.end()) tests.push_back(t.test);
    for (std::size_t i = 0; i < tests.size() && i < runs.size(); ++i) {
        const SimulationResult& r = runs[i];
        const auto broke = r.features.find(SimulationKey::BrokenBondFraction);
        if (broke == r.features.end() || broke->second > 0.0 || r.curve.y.empty()) continue;
        const CalibrationTarget* t = nullptr;
        for (const auto& p : peaks)
            if (p.test == tests[i]) t = &p;
        const bool torsion = traitsOf(t->request.protocol.kind).angular;
        const std::string& name = torsion ? params.shearStrength : params.normalStrength;
        const auto stress = r.diagnostics.find(torsion ? SimulationKey::BondShearStressMax_Pa
                                                       : SimulationKey::BondNormalStressMax_Pa);
        const double endLoad = std::abs(r.curve.y.back()) * (torsion ? 1e3 : 1.0);  // N mm or N, as the peak target
        if (name.empty() || stress == r.diagnostics.end() || !(stress->second > 0.0) || !(endLoad > 0.0)) continue;
        const double v = stress->second * t->measured / endLoad;
        if (!wanted.count(name) || v < wanted[name]) wanted[name] = v;
    }
    for (const auto& [name, v] : wanted)
        for (auto& f : factors)
            if (f.name == name) {
                const double ratio = f.logScale ? std::sqrt(f.high / f.low) : 0.0;
                notes.push_back("strength stage: no bond broke at the start (" + name + " = " + std::to_string(current.get(name)) +
                                "); moved to " + std::to_string(v) + ", where the most loaded bond would break at the measured peak");
                current.values[name] = v;
                if (ratio > 0) f.low = v / ratio, f.high = v * ratio;
                else f.low = 0.5 * v, f.high = 1.5 * v;
            }
    (void)probe;
}

}  // namespace

std::vector<CalibrationTarget> elasticTargets(const std::vector<CalibrationTarget>& targets, double extentFactor) {
    std::vector<CalibrationTarget> out;
    for (const auto& t : targets) {
        if (!isElasticFeature(t.feature)) continue;
        CalibrationTarget e = t;
        double& end = e.request.protocol.endDisplacement;
        e.request.protocol.extendUntilPeak = 1.0;  // meant to stay elastic: its peak is its end
        if (t.linearEnd > 0.0) {
            const double elastic = extentFactor * t.linearEnd;
            end = end > 0.0 ? std::min(end, elastic) : elastic;
        }
        out.push_back(std::move(e));
    }
    // One run per test: the targets of one test must ask for the same extent.
    for (auto& t : out)
        for (const auto& u : out)
            if (u.test == t.test)
                t.request.protocol.endDisplacement =
                    std::max(t.request.protocol.endDisplacement, u.request.protocol.endDisplacement);
    return out;
}

StagedCalibrationResult calibrateStaged(RunPool& pool, const StagedCalibrationParams& params, Feedback& feedback) {
    if (params.targets.empty()) throw Error("calibration: no targets");
    StagedCalibrationResult out;
    ParameterSet current = params.start;
    const std::vector<CalibrationTarget> elastic = elasticTargets(params.targets, params.elasticExtentFactor);
    bool hasFailureTarget = false;
    for (const auto& t : params.targets) hasFailureTarget = hasFailureTarget || !isElasticFeature(t.feature);

    const bool stiffness = !elastic.empty() && params.stiffnessFactors.size() >= 2;
    const bool strength = hasFailureTarget && params.strengthFactors.size() >= 2;
    if (elastic.empty())
        out.skipped.push_back("stiffness: no slope, stiffness or modulus among the targets, so the stiffnesses (" +
                              joined(params.stiffnessFactors) + ") stay at their start values");
    else if (!stiffness)
        out.skipped.push_back("stiffness: fewer than two stiffness factors");
    if (!hasFailureTarget)
        out.skipped.push_back("strength: no peak or displacement at peak among the targets, so the strengths (" +
                              joined(params.strengthFactors) + ") stay at their start values");
    else if (!strength)
        out.skipped.push_back("strength: fewer than two strength factors");

    const double end1 = stiffness && strength ? 0.5 : stiffness ? 0.95 : 0.0;
    if (stiffness) {
        CalibrationParams p = params.engine;
        p.factors = params.stiffnessFactors;
        p.targets = elastic;
        p.base = current;
        p.stageSeed = 1;
        p.label = "stiffness";
        SubFeedback fb(feedback, 0.0, end1);
        feedback.message("stiffness stage: " + joined(p.factors) + " on " + std::to_string(elastic.size()) +
                         " elastic target(s)");
        out.stages.push_back(calibrate(pool, p, fb));
        out.stageNames.push_back("stiffness");
        current = out.stages.back().optimum;
    }
    std::vector<CalibrationFactor> strengthFactors = params.strengthFactors;
    if (strength) {
        SubFeedback fb(feedback, end1, end1 + 0.02);
        probeStrengths(pool, params, current, strengthFactors, out.notes, fb);
    }
    if (strength) {
        CalibrationParams p = params.engine;
        p.factors = strengthFactors;
        p.targets = params.targets;
        p.base = current;
        p.stageSeed = 2;
        p.label = "strength";
        SubFeedback fb(feedback, end1, 0.95);
        feedback.message("strength stage: " + joined(p.factors) + " on " + std::to_string(p.targets.size()) +
                         " target(s)");
        out.stages.push_back(calibrate(pool, p, fb));
        out.stageNames.push_back("strength");
        current = out.stages.back().optimum;
    }
    for (const auto& s : out.stages)
        for (const auto& w : s.warnings) out.warnings.push_back(w);
    out.optimum = current;
    out.optimum.name = "calibrated";

    // Every target at the optimum, each test to its full extent.
    SubFeedback fc(feedback, 0.95, 1.0);
    out.confirmation = runAt(pool, out.optimum, params.targets, params.engine.preset, params.engine.replicates,
                             params.engine.seed, kFinalConfirmationStage, fc, &out.confirmationRuns, true);
    out.confirmation.name = "confirmation";
    for (const auto& t : params.targets)
        if (std::find(out.confirmationTests.begin(), out.confirmationTests.end(), t.test) == out.confirmationTests.end())
            out.confirmationTests.push_back(t.test);
    std::map<std::string, double> mean;
    std::map<std::string, int> n;
    for (const auto& r : out.confirmation.runs)
        for (const auto& [id, v] : r.values)
            if (std::isfinite(v)) {
                mean[id] += v;
                ++n[id];
            }
    for (const auto& t : params.targets) {
        const double v = n[t.id()] > 0 ? mean[t.id()] / n[t.id()] : std::numeric_limits<double>::quiet_NaN();
        out.confirmed[t.id()] = v;
        out.confirmedErrorPercent[t.id()] = std::abs(t.measured - v) / std::abs(t.measured) * 100.0;
        if (!std::isfinite(v))
            out.warnings.push_back("the confirmation run at the optimum gives no " + t.id());
    }
    out.confirmedCombinedErrorPercent = combinedErrorPercent(params.targets, out.confirmed);
    feedback.setProgress(1.0);
    return out;
}

nlohmann::json StagedCalibrationResult::toJson() const {
    nlohmann::json j;
    nlohmann::json stagesJ = nlohmann::json::array();
    for (std::size_t i = 0; i < stages.size(); ++i) {
        nlohmann::json s = stages[i].toJson();
        s["name"] = stageNames[i];
        stagesJ.push_back(std::move(s));
    }
    j["stages"] = stagesJ;
    j["skipped_stages"] = skipped;
    j["notes"] = notes;
    j["optimum"] = optimumJson(optimum);
    j["confirmation"] = confirmationJson(confirmed, confirmedErrorPercent, confirmedCombinedErrorPercent);
    j["warnings"] = warnings;
    return j;
}

}  // namespace petiolab::fitting
