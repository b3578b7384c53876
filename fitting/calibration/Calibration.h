#pragma once
// The calibration path of DESIGN.md section 1, driven through core's Simulator
// interface (fitting/ never sees sim/): Plackett-Burman screening with ANOVA p
// and Lenth's margin of error -> steepest path on the relative error for the
// significant factors (others at mid values) -> rotatable CCD with centre
// points around the best step -> quadratic response surface + ANOVA per
// target (pure error from centre points and seed replicates) -> optimum toward
// the measured target(s), all distinct solutions ranked -> confirmation run.
// Several targets (features of several tests) are calibrated jointly: the
// combined error weights their relative errors, the optimum maximises the
// Derringer-Suich desirability of hitting every target.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/Feedback.h"
#include "core/ParameterSet.h"
#include "fitting/calibration/CalibrationStage.h"
#include "fitting/calibration/CalibrationTarget.h"
#include "fitting/calibration/RunPool.h"
#include "fitting/doe/ResponseOptimiser.h"

namespace petiolab::fitting {

struct CalibrationParams {
    std::vector<CalibrationFactor> factors;   // screening ranges
    std::vector<CalibrationTarget> targets;
    ParameterSet base;                        // every other model parameter
    std::string preset = "coarse";
    int replicates = 1;                       // seeds per design point (pure error)
    std::uint64_t seed = 1;
    int screeningRuns = 12;                   // Plackett-Burman size
    double alpha = 0.05;                      // ANOVA p and Lenth ME level
    int maxRsmFactors = 3;                    // the study's CCD had 3
    double steepestStep = 0.5;                // coded length of the largest component per step
    int steepestSteps = 6;
    double ccdHalfRange = 0.5;                // CCD factorial half-range, in screening coded units
    int ccdCenterPoints = 6;                  // the study's 6
    // Strengths (DESIGN.md: the study's never break a bond). When the
    // confirmation breaks no bond and strengthTargets are given (features of
    // the target tests that only breakage sets, e.g. bending's
    // displacement_at_peak_mm), a second rotatable CCD varies the normal
    // stiffness around its optimum (+- strengthStiffnessHalfRange of it) and
    // the two strengths, over [strengthLowFraction,
    // strengthHighFraction] x the largest bond stress of the confirmation
    // run, toward targets + strengthTargets jointly, each test run
    // strengthExtentFactor further.
    bool fitStrengths = true;
    std::vector<CalibrationTarget> strengthTargets;
    double strengthLowFraction = 0.05;
    double strengthHighFraction = 1.5;
    // Breakage only lowers the force at a given displacement, so the normal
    // stiffness may only need to rise: its axial span is [low, high] x optimum.
    double strengthStiffnessLow = 0.9;
    double strengthStiffnessHigh = 2.0;
    // The strength stage runs each test this much further than the stiffness
    // stage did (which ends at the measured peak), so a peak can show.
    double strengthExtentFactor = 1.5;
};

struct CalibrationResult {
    CalibrationStage screening;
    CalibrationStage steepest;
    CalibrationStage ccd;
    CalibrationStage confirmation;
    std::vector<std::string> significant;     // factors carried into the CCD
    std::vector<FactorCoding> ccdCoding;      // SI coding of the CCD factors
    OptimiserResult solutions;                // ranked, in CCD coded/actual units
    ParameterSet optimum;                     // base + calibrated factors
    // The strength stage (empty unless it ran) and its confirmation.
    bool strengthsFitted = false;
    CalibrationStage strength;
    std::vector<FactorCoding> strengthCoding;
    OptimiserResult strengthSolutions;
    CalibrationStage strengthConfirmation;
    std::map<std::string, double> confirmed;  // target id -> mean simulated value (last confirmation)
    // First replicate of each target test at the final optimum (overlays).
    std::vector<SimulationResult> confirmationRuns;
    std::vector<std::string> confirmationTests;  // their test labels
    std::map<std::string, double> confirmedErrorPercent;
    double confirmedCombinedErrorPercent = 0.0;
    std::vector<std::string> warnings;
    nlohmann::json toJson() const;
};

// Combined relative error sqrt(sum w R_f^2 / sum w) in percent; with one
// target it is that target's R_f.
double combinedErrorPercent(const std::vector<CalibrationTarget>& targets,
                            const std::map<std::string, double>& simulated);

// A reproducible seed per (base, stage, point, replicate) (splitmix64).
std::uint64_t runSeed(std::uint64_t base, int stage, int point, int replicate);

CalibrationResult calibrate(RunPool& pool, const CalibrationParams& params, Feedback& feedback);

// Runs every target's test at `parameters` with the replicates' seeds and
// returns the stage (one StageRun per replicate), for confirmation and
// validation.
CalibrationStage runAt(RunPool& pool, const ParameterSet& parameters, const std::vector<CalibrationTarget>& targets,
                       const std::string& preset, int replicates, std::uint64_t seed, int stageId,
                       Feedback& feedback, std::vector<SimulationResult>* firstReplicateResults = nullptr,
                       bool allowMissing = false);  // missing features: NaN instead of an error

}  // namespace petiolab::fitting
