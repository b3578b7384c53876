#pragma once
// One stage of the calibration path of DESIGN.md section 1, driven through
// core's Simulator interface (fitting/ never sees sim/): a two-level screening
// (Plackett-Burman when there are more factors than the CCD takes, else the
// full factorial) with ANOVA p and Lenth's margin of error -> steepest path on
// the combined relative error, past the screening range until the error stops
// falling -> rotatable CCD with centre points around the best step ->
// quadratic response surface + ANOVA per target (pure error from centre points
// and seed replicates) -> optimum toward the measured target(s), all distinct
// solutions ranked -> confirmation run. Several targets (features of several
// tests) are calibrated jointly: the combined error weights their relative
// errors, the optimum maximises the Derringer-Suich desirability of hitting
// every target.
//
// A run that gives no value for a target (e.g. not quasi-static: no features)
// is left out of the stage's models and listed in its analysis; a target no
// run of a stage gives is an error naming what the runs report and why.
// StagedCalibration.h puts two such stages (stiffness, then strength) in a row.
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
    int stageSeed = 0;                        // keeps the seeds of two stages of one calibration apart
    int screeningRuns = 12;                   // Plackett-Burman size, when it is used
    double alpha = 0.05;                      // ANOVA p and Lenth ME level
    int maxRsmFactors = 3;                    // the study's CCD had 3
    double steepestStep = 0.5;                // coded length of the largest component per step
    // The path goes on, batch by batch, while the error keeps falling (past the
    // screening range: that is what the steepest path is for), up to this many steps.
    int steepestMaxSteps = 12;
    int steepestBatch = 2;                    // steps simulated together (the pool runs them in parallel)
    // Sequential steepest descent: another screening around the path's best
    // point and another path, while the path moved and its best combined
    // error is above steepestDoneBelowPercent, up to steepestRounds paths.
    int steepestRounds = 3;
    double steepestDoneBelowPercent = 5.0;
    double ccdHalfRange = 0.5;                // CCD factorial half-range, in screening coded units
    int ccdCenterPoints = 6;                  // the study's 6
    int ccdRounds = 3;                        // CCDs re-centred on an optimum that lies on the design's sphere
    // ... unless the surfaces predict a combined error below this there: well
    // inside the lab's replicate scatter (2-3 % per target mean), where another
    // design cannot be told from the first.
    double ccdDoneBelowPercent = 1.0;
    std::string label;                        // stage name in messages ("stiffness", "strength")
};

struct CalibrationResult {
    CalibrationStage screening;
    CalibrationStage steepest;
    CalibrationStage ccd;
    CalibrationStage confirmation;
    std::vector<std::string> significant;     // factors carried into the CCD
    // The CCD's coding, in the units the design was built in: log10 of the
    // value for log-scale factors (ccdFactors says which), SI otherwise.
    std::vector<FactorCoding> ccdCoding;
    std::vector<CalibrationFactor> ccdFactors;  // the same ranges in SI
    OptimiserResult solutions;                // ranked, in CCD coded/coding units
    ParameterSet optimum;                     // base + calibrated factors
    std::map<std::string, double> confirmed;  // target id -> mean simulated value (confirmation)
    // First replicate of each target test at the optimum (overlays).
    std::vector<SimulationResult> confirmationRuns;
    std::vector<std::string> confirmationTests;  // their test labels
    std::map<std::string, double> confirmedErrorPercent;
    double confirmedCombinedErrorPercent = 0.0;
    std::vector<std::string> warnings;
    nlohmann::json toJson() const;
};

// Combined relative error sqrt(sum w R_f^2 / sum w) in percent over the
// targets `simulated` gives a finite value for; with one target it is that
// target's R_f.
double combinedErrorPercent(const std::vector<CalibrationTarget>& targets,
                            const std::map<std::string, double>& simulated);

// The "optimum" and "confirmation" blocks every calibration's JSON shares
// (one stage's and the staged calibration's), written in one place so the two
// cannot drift apart.
nlohmann::json optimumJson(const ParameterSet& optimum);
nlohmann::json confirmationJson(const std::map<std::string, double>& simulated,
                                const std::map<std::string, double>& relativeErrorPercent, double combinedErrorPercent);

// A reproducible seed per (base, stage, point, replicate) (splitmix64).
std::uint64_t runSeed(std::uint64_t base, int stage, int point, int replicate);

// The coding a factor's designs are built in (log10 of the range for a
// log-scale factor) and the parameter value of a coding-unit value.
FactorCoding codingOf(const CalibrationFactor& factor);
double parameterValue(const CalibrationFactor& factor, double codingValue);

CalibrationResult calibrate(RunPool& pool, const CalibrationParams& params, Feedback& feedback);

// Runs every target's test at each of `points` (factor values over `base`),
// one replicate, all with one seed (so differences between the points are the
// parameters', not the packing's: finite differences); values NaN where a run
// gives none. `runs` (optional) receives every run, point by point, one per
// distinct test in the targets' order.
CalibrationStage evaluateAtOneSeed(RunPool& pool, const ParameterSet& base, const std::vector<CalibrationTarget>& targets,
                                   const std::string& preset, std::uint64_t seed, int stageId,
                                   const std::vector<std::map<std::string, double>>& points, Feedback& feedback,
                                   std::vector<SimulationResult>* runs = nullptr);

// Runs every target's test at `parameters` with the replicates' seeds and
// returns the stage (one StageRun per replicate), for confirmation and
// validation.
CalibrationStage runAt(RunPool& pool, const ParameterSet& parameters, const std::vector<CalibrationTarget>& targets,
                       const std::string& preset, int replicates, std::uint64_t seed, int stageId,
                       Feedback& feedback, std::vector<SimulationResult>* firstReplicateResults = nullptr,
                       bool allowMissing = false);  // missing features: NaN instead of an error

}  // namespace petiolab::fitting
