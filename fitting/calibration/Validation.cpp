#include "fitting/calibration/Validation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/Error.h"
#include "fitting/curves/CurveSimilarity.h"

namespace petiolab::fitting {

namespace {

constexpr int kValidationStage = 5;

}  // namespace

ValidationResult validate(RunPool& pool, const ParameterSet& parameters, const std::vector<CalibrationTarget>& heldOut,
                          const std::string& preset, int replicates, std::uint64_t seed, Feedback& feedback) {
    ValidationResult out;
    if (heldOut.empty()) return out;
    const CalibrationStage s =
        runAt(pool, parameters, heldOut, preset, replicates, seed, kValidationStage, feedback, &out.simulated,
              /*allowMissing=*/true);
    std::map<std::string, double> mean;
    for (const auto& r : s.runs)
        for (const auto& [id, v] : r.values) mean[id] += v / static_cast<double>(s.runs.size());
    // runAt returns the first replicate's result of each distinct test in
    // first-seen order; map test label -> its simulated curve.
    std::map<std::string, const SimulationResult*> curveOf;
    {
        std::set<std::string> seen;
        std::size_t k = 0;
        for (const auto& t : heldOut)
            if (seen.insert(t.test).second && k < out.simulated.size()) curveOf[t.test] = &out.simulated[k++];
    }
    for (const auto& t : heldOut) {
        ValidationRow row;
        row.test = t.test;
        row.feature = t.feature;
        row.measured = t.measured;
        row.simulated = mean.at(t.id());
        if (std::isfinite(row.simulated)) {
            row.relativeErrorPercent = relativeErrorPercent(t.measured, row.simulated);
        } else {
            row.relativeErrorPercent = std::numeric_limits<double>::quiet_NaN();
            row.note = "the simulated " + t.test + " run gives no " + t.feature;
            if (curveOf.count(t.test))
                for (const auto& w : curveOf[t.test]->warnings) row.note += "; " + w;
            feedback.warning("validation of " + t.id() + ": " + row.note);
        }
        if (t.measuredCurve && curveOf.count(t.test)) {
            try {
                // Magnitudes: a left-handed lab torsion runs negative in angle
                // and torque while the solver reports a positive twist.
                row.rk = curveSimilarity(magnitudes(*t.measuredCurve), magnitudes(curveOf[t.test]->curve)).rk;
            } catch (const Error& e) {
                feedback.warning("R_k of " + t.test + ": " + e.message());
            }
        }
        out.rows.push_back(row);
    }
    return out;
}

nlohmann::json ValidationResult::toJson() const {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rows) {
        nlohmann::json o = {{"test", r.test}, {"feature", r.feature}, {"measured", r.measured},
                            {"simulated", r.simulated}, {"R_f_percent", r.relativeErrorPercent}};
        o["R_k"] = r.rk ? nlohmann::json(*r.rk) : nlohmann::json(nullptr);
        if (!r.note.empty()) o["note"] = r.note;
        j.push_back(o);
    }
    return j;
}

}  // namespace petiolab::fitting
