#pragma once
// Validation of a calibrated parameter set on tests held out of the
// calibration (DESIGN.md section 1): per feature the measured and simulated
// values and R_f; per test R_k between the measured and the simulated curve
// (500 points before the maximum). And cross-validation: calibrate on all
// tests but one, predict the one left out, for each choice, because a model
// calibrated on one test alone can hide a gap.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fitting/calibration/Calibration.h"

namespace petiolab::fitting {

struct ValidationRow {
    std::string test;
    std::string feature;
    double measured = 0.0;
    double simulated = 0.0;          // mean over replicates
    double relativeErrorPercent = 0.0;  // R_f
    std::optional<double> rk;        // R_k of the test's curves, when a measured curve is given
    std::string note;                // why simulated is not a number (NaN), when it is not
};

struct ValidationResult {
    std::vector<ValidationRow> rows;
    std::vector<SimulationResult> simulated;  // first replicate of each held-out test (for overlays)
    nlohmann::json toJson() const;
};

ValidationResult validate(RunPool& pool, const ParameterSet& parameters, const std::vector<CalibrationTarget>& heldOut,
                          const std::string& preset, int replicates, std::uint64_t seed, Feedback& feedback);

struct CrossValidationFold {
    std::string heldOutTest;
    std::vector<std::string> calibratedOn;
    ParameterSet optimum;
    ValidationResult prediction;
};

// One fold per distinct test label in params.targets (needs at least two).
std::vector<CrossValidationFold> crossValidate(RunPool& pool, const CalibrationParams& params, Feedback& feedback);

nlohmann::json toJson(const std::vector<CrossValidationFold>& folds);

}  // namespace petiolab::fitting
