#pragma once
// `petiolab calibrate STUDY` below the widgets: a calibration that fits any
// lab's specimens (issue 12). From the study's own tests: the model section,
// joint targets weighted by the lab's replicate scatter, virtual tests that run
// past the measured failure; from the packing: its effective-property map
// (EffectivePropertyMap.h), inverted on the measured moduli and strengths for
// the start and the ranges; then the staged DOE path (stiffness, strength),
// the identifiability of every parameter at the optimum, the curve-shape gate
// of every test, and validation on tests held out of a calibration: by default
// leave one test kind out (calibrate on the others, predict it). Everything
// goes into calibration/ (CalibrationWriter.h); every run is cached in
// calibration/cache/, so a re-run simulates nothing.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/workflow/StudyAnalysis.h"
#include "app/workflow/calibration/CalibrationTargets.h"
#include "core/Feedback.h"
#include "core/Study.h"
#include "fitting/calibration/CalibrationStart.h"
#include "fitting/calibration/CurveShapeGate.h"
#include "fitting/calibration/EffectivePropertyMap.h"
#include "fitting/calibration/Identifiability.h"
#include "fitting/calibration/StagedCalibration.h"
#include "fitting/calibration/Validation.h"

namespace petiolab::app {

struct CalibrationWorkflowOptions {
    // The preset every parameter not calibrated is taken from, unless the user
    // names another (`petiolab calibrate --base`, the Calibration page).
    static constexpr const char* kDefaultBasePreset = "study-calibrated";
    // "<test kind>.<feature>[:weight]"; empty = the study's joint targets
    // (defaultTargetSpecs: every kind's slope, peak and peak position).
    std::vector<std::string> targets;
    // "auto": leave one test kind out, when the study has two or more; test
    // kinds or "<kind>.<feature>": held out of the calibration and predicted;
    // "<field>=<value>" (part, moisture_group, direction): that group's tests
    // held out; "none".
    std::vector<std::string> holdout{"auto"};
    // "data": start and ranges from the study's own moduli and strengths;
    // "study": the paper's Table 3 (fitting::studyBondFactors).
    std::string ranges = "data";
    std::vector<fitting::CalibrationFactor> factors;  // given explicitly: these, instead of `ranges`
    ParameterSet base;           // the other model parameters (the CLI loads a preset)
    std::string preset = "coarse";
    int replicates = 1;
    int jobs = 0;
    std::uint64_t seed = 1;
    double radius_m = 0.0;       // > 0: this circle for every test
    std::string radiusKind = "as given";
    double extentMargin = 0.25;      // past the group's failure
    double validationMargin = 0.5;   // held-out tests
    double stiffnessRangeFactor = 1.5;
    double strengthRangeFactor = 1.5;
    bool identifiability = true;
    fitting::CurveShapeGateParams shapeGate;
};

// One calibration of a set of targets: where it started and what it gave.
struct CalibrationRun {
    std::vector<fitting::CalibrationTarget> targets;
    fitting::CalibrationStart start;
    fitting::StagedCalibrationResult result;
};

// A calibration without some tests, and its prediction of them.
struct ValidationFold {
    std::string heldOut;                    // "torsion", "moisture_group=III", ...
    std::vector<std::string> calibratedOn;  // target ids
    ParameterSet optimum;
    fitting::ValidationResult prediction;
    std::vector<std::string> undetermined;  // what the fold's targets leave open, and which test would close it
};

struct CalibrationWorkflowResult {
    CalibrationRun main;
    fitting::EffectivePropertyMap map;
    std::optional<fitting::IdentifiabilityReport> identifiability;
    std::vector<std::string> shapeTests;
    std::vector<fitting::CurveShapeVerdict> shapes;  // per test of the main calibration
    std::string validationKind;                      // in words
    std::vector<ValidationFold> folds;
    std::vector<fitting::CalibrationTarget> heldOut; // every held-out target (over the folds)
    std::map<std::string, ModelSection> sections;    // per test kind
    double particleDiameter_m = 0.0;
    fitting::RunPoolStats runs;
    double wall_s = 0.0;
    std::vector<std::string> warnings;
    std::string summary;
    nlohmann::json toJson() const;
    // Every held-out row of every fold.
    std::vector<fitting::ValidationRow> validationRows() const;
};

// The study's own validation error (DESIGN.md section 1) for "<kind>.<feature>",
// or a negative value when the study reports none.
double studyErrorPercent(const std::string& targetId);

CalibrationWorkflowResult runCalibration(const Study& study, Simulator& simulator,
                                         const fitting::SimulatorFactory& factory,
                                         const CalibrationWorkflowOptions& options, Feedback& feedback);

// The summary text of a finished calibration (CalibrationSummary.cpp).
std::string calibrationSummary(const Study& study, const CalibrationWorkflowOptions& options,
                               const CalibrationWorkflowResult& result);

// Writes everything into <study>/calibration/, each file atomically.
void writeCalibration(const CalibrationWorkflowResult& result, const std::filesystem::path& folder);

}  // namespace petiolab::app
