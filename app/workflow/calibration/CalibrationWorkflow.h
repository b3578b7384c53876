#pragma once
// `petiolab calibrate STUDY` below the widgets (issue 6): measured targets
// from the study's own curves, the calibration path through any Simulator,
// validation on held-out tests, and the calibration/ folder with designs
// (CSV), ANOVAs (JSON), the optimum parameter set (JSON usable by `petiolab
// simulate --params`), the validation table beside the study's own errors,
// and a plain summary. Every run is cached in calibration/cache/.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/Feedback.h"
#include "app/workflow/StudyAnalysis.h"
#include "core/Study.h"
#include "fitting/calibration/Calibration.h"
#include "fitting/calibration/Validation.h"

namespace petiolab::app {

struct CalibrationWorkflowOptions {
    std::vector<std::string> targets{"bending.peak_force_N"};  // "<test kind>.<feature>"
    std::vector<std::string> holdout{"tension.peak_force_N", "tension.stiffness_N_per_mm", "torsion.peak_torque_Nmm",
                                     "torsion.G_MPa"};
    std::vector<fitting::CalibrationFactor> factors = fitting::studyBondFactors();
    ParameterSet base;           // the other model parameters (the CLI loads a preset)
    std::string preset = "coarse";
    int replicates = 1;
    int jobs = 0;
    std::uint64_t seed = 1;
    // Circle standing in for the section; 0 = the equal-area circle of the
    // study's section records (modelRadius).
    double radius_m = 0.0;
    std::string radiusKind = "as given";
    // Each calibration test runs to this multiple of the measured mean
    // abscissa at the peak (0 = the solver's default extent): to the peak, as
    // the study calibrated the peak force; the strength stage runs 1.5x as far
    // (CalibrationParams::strengthExtentFactor). Held-out tests run
    // validationOverrun as far, so their simulated peak can show.
    double extentOverrun = 1.0;
    double validationOverrun = 1.5;
    // Fit the bond strengths when the stiffness optimum breaks no bond
    // (targets: the abscissa at the peak of each calibration test).
    bool fitStrengths = true;
    bool crossValidate = false;
};

struct CalibrationWorkflowResult {
    fitting::CalibrationResult calibration;
    fitting::ValidationResult validation;
    std::vector<fitting::CrossValidationFold> folds;
    std::vector<fitting::CalibrationTarget> targets;
    std::vector<fitting::CalibrationTarget> heldOut;
    std::vector<fitting::CalibrationTarget> strengthTargets;  // used when the strength stage ran
    fitting::RunPoolStats runs;
    std::string summary;
    nlohmann::json toJson() const;
};

// The study's own validation error (DESIGN.md section 1) for "<kind>.<feature>",
// or a negative value when the study reports none.
double studyErrorPercent(const std::string& targetId);

// The model's circle: the user's radius, else the equal-area circle of the
// study's section records, else 3.5 mm; with the words that say which.
std::pair<double, std::string> modelRadius(const Study& study, const CalibrationWorkflowOptions& options);

// Measured targets for "<kind>.<feature>" specs: the mean of that feature over
// the study's analysed tests of that kind; the first such curve is kept for R_k.
std::vector<fitting::CalibrationTarget> measuredTargets(const Study& study, const std::vector<std::string>& specs,
                                                        const CalibrationWorkflowOptions& options,
                                                        Feedback& feedback);

// The same from a curve analysis already made (the workflow analyses once).
std::vector<fitting::CalibrationTarget> measuredTargets(const Study& study, const StudyAnalysisResult& analysis,
                                                        const std::vector<std::string>& specs,
                                                        const CalibrationWorkflowOptions& options);

CalibrationWorkflowResult runCalibration(const Study& study, Simulator& simulator,
                                         const fitting::SimulatorFactory& factory,
                                         const CalibrationWorkflowOptions& options, Feedback& feedback);

// Writes everything into <study>/calibration/, each file atomically.
void writeCalibration(const CalibrationWorkflowResult& result, const std::filesystem::path& folder);

}  // namespace petiolab::app
