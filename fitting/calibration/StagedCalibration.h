#pragma once
// The baseline calibration of a bonded-particle model as two stages of the
// DOE path (Calibration.h), in the order the physics allows:
//  1. stiffness: the bond stiffnesses (and the contact modulus) on the elastic
//     targets (slopes, stiffness, G), each run stopped a little past where the
//     measured curve stops being linear. Before the first bond breaks the
//     model is elastic, so the strengths cannot move these targets;
//  2. strength: the bond strengths on every target (peaks, displacements at
//     peak, and the slopes again, so a strength that breaks bonds early cannot
//     buy a peak with the stiffness), the stiffnesses held at stage 1's optimum.
// Each stage screens, follows the steepest path (past its range when the
// error keeps falling) and fits its CCD around where that stopped. A final
// confirmation runs every target at the optimum.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fitting/calibration/Calibration.h"

namespace petiolab::fitting {

struct StagedCalibrationParams {
    CalibrationParams engine;  // preset, replicates, seed, alpha, path and CCD settings (factors/targets/base unused)
    std::vector<CalibrationTarget> targets;
    std::vector<CalibrationFactor> stiffnessFactors;  // ranges (around the start)
    std::vector<CalibrationFactor> strengthFactors;
    ParameterSet start;  // every model parameter, the factors at their start values
    // The stiffness stage's runs end at this multiple of each target's
    // linearEnd (never past the target's own extent).
    double elasticExtentFactor = 1.5;
    // The strength parameters' names (optional). A test of a peak target that
    // breaks no bond at the strength stage's start has no peak to move: the
    // strength it loads (normal: tension, bending; shear: torsion) is then
    // moved to where its most loaded bond would break at the measured peak
    // (its bond stress at the end of the run, scaled by measured peak over the
    // run's end load), and its range with it.
    std::string normalStrength, shearStrength;
};

struct StagedCalibrationResult {
    std::vector<std::string> stageNames;   // "stiffness", "strength" (those that ran)
    std::vector<CalibrationResult> stages;
    std::vector<std::string> skipped;      // stages that could not run, with why
    std::vector<std::string> notes;        // e.g. strength starts moved because nothing broke
    ParameterSet optimum;
    CalibrationStage confirmation;         // every target at the optimum, full extent
    std::map<std::string, double> confirmed;
    std::map<std::string, double> confirmedErrorPercent;
    double confirmedCombinedErrorPercent = 0.0;
    std::vector<SimulationResult> confirmationRuns;  // first replicate per test
    std::vector<std::string> confirmationTests;
    std::vector<std::string> warnings;
    nlohmann::json toJson() const;
};

StagedCalibrationResult calibrateStaged(RunPool& pool, const StagedCalibrationParams& params, Feedback& feedback);

// The targets of the stiffness stage: the elastic ones, each run only to
// elasticExtentFactor x its linearEnd.
std::vector<CalibrationTarget> elasticTargets(const std::vector<CalibrationTarget>& targets, double extentFactor);

}  // namespace petiolab::fitting
