#pragma once
// Validation of a calibrated parameter set on tests held out of the
// calibration (DESIGN.md section 1): per feature the measured and simulated
// values and R_f; per test R_k between the measured and the simulated curve
// (500 points before the maximum). Leave-one-kind-out validation, which
// calibrates from each fold's own data, lives in the calibration workflow
// (app/workflow/calibration).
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

}  // namespace petiolab::fitting
