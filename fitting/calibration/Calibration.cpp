#include "fitting/calibration/Calibration.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "fitting/calibration/CalibrationStageTools.h"
#include "fitting/calibration/SequentialCalibration.h"

namespace petiolab::fitting {

using nlohmann::json;

FactorCoding codingOf(const CalibrationFactor& f) {
    if (f.logScale) {
        if (!(f.low > 0.0) || !(f.high > 0.0))
            throw Error("factor " + f.name + ": a log-scale range must be positive");
        return {f.name, std::log10(f.low), std::log10(f.high)};
    }
    return {f.name, f.low, f.high};
}

double parameterValue(const CalibrationFactor& f, double codingValue) {
    return f.logScale ? std::pow(10.0, codingValue) : codingValue;
}

double combinedErrorPercent(const std::vector<CalibrationTarget>& targets,
                            const std::map<std::string, double>& simulated) {
    double sum = 0.0, wsum = 0.0;
    for (const auto& t : targets) {
        const auto it = simulated.find(t.id());
        if (it == simulated.end() || !std::isfinite(it->second)) continue;
        const double rf = std::abs(t.measured - it->second) / std::abs(t.measured) * 100.0;
        sum += t.weight * rf * rf;
        wsum += t.weight;
    }
    return wsum > 0.0 ? std::sqrt(sum / wsum) : stagetools::kNaN;
}

std::uint64_t runSeed(std::uint64_t base, int stage, int point, int replicate) {
    auto mix = [](std::uint64_t z) {
        z += 0x9e3779b97f4a7c15ull;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    };
    std::uint64_t h = mix(base);
    h = mix(h ^ static_cast<std::uint64_t>(stage));
    h = mix(h ^ static_cast<std::uint64_t>(point));
    h = mix(h ^ static_cast<std::uint64_t>(replicate));
    return h == 0 ? 1 : h;
}

CalibrationStage runAt(RunPool& pool, const ParameterSet& parameters, const std::vector<CalibrationTarget>& targets,
                       const std::string& preset, int replicates, std::uint64_t seed, int stageId,
                       Feedback& feedback, std::vector<SimulationResult>* firstReplicateResults, bool allowMissing) {
    return stagetools::evaluate(pool, parameters, targets, preset, std::max(1, replicates), seed, stageId, {{}}, {},
                                feedback, firstReplicateResults, allowMissing);
}

CalibrationStage evaluateAtOneSeed(RunPool& pool, const ParameterSet& base, const std::vector<CalibrationTarget>& targets,
                                   const std::string& preset, std::uint64_t seed, int stageId,
                                   const std::vector<std::map<std::string, double>>& points, Feedback& feedback,
                                   std::vector<SimulationResult>* runs) {
    return stagetools::evaluate(pool, base, targets, preset, 1, seed, stageId, points, {}, feedback, runs, true, 1, true);
}

// The stages, and the state they hand on, are SequentialCalibration's.
CalibrationResult calibrate(RunPool& pool, const CalibrationParams& params, Feedback& feedback) {
    return SequentialCalibration(pool, params, feedback).run();
}

json CalibrationResult::toJson() const {
    json j;
    j["screening"] = screening.analysis;
    j["steepest"] = steepest.analysis;
    j["ccd"] = ccd.analysis;
    j["significant_factors"] = significant;
    j["ccd_coding"] = ccdCoding;
    json factors = json::array();
    for (const auto& f : ccdFactors)
        factors.push_back({{"name", f.name}, {"low", f.low}, {"high", f.high}, {"log_scale", f.logScale}});
    j["ccd_factors"] = factors;
    j["solutions"] = solutions;
    j["optimum"] = optimumJson(optimum);
    j["confirmation"] = confirmationJson(confirmed, confirmedErrorPercent, confirmedCombinedErrorPercent);
    j["warnings"] = warnings;
    return j;
}

json optimumJson(const ParameterSet& optimum) {
    return {{"name", optimum.name}, {"values", optimum.values}, {"options", optimum.options}};
}

json confirmationJson(const std::map<std::string, double>& simulated,
                      const std::map<std::string, double>& relativeErrorPercent, double combinedErrorPercent) {
    return {{"simulated", simulated},
            {"relative_error_percent", relativeErrorPercent},
            {"combined_error_percent", combinedErrorPercent}};
}

}  // namespace petiolab::fitting
