#pragma once
// Internal to fitting/calibration: the pieces one calibration stage is built
// from (running a design's points, per-point means, the models' data, the
// CCD stage with its optimum), shared by Calibration.cpp (runAt,
// evaluateAtOneSeed) and SequentialCalibration.cpp (the stages of
// calibrate()). They live in a nested namespace so they cannot clash with the
// same-named helpers other files keep in their anonymous namespaces.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "core/Feedback.h"
#include "core/ParameterSet.h"
#include "fitting/calibration/Calibration.h"
#include "fitting/calibration/CalibrationStage.h"
#include "fitting/calibration/CalibrationTarget.h"
#include "fitting/calibration/RunPool.h"
#include "fitting/doe/Design.h"
#include "fitting/doe/FactorCoding.h"
#include "fitting/doe/RegressionFit.h"
#include "fitting/doe/ResponseOptimiser.h"

namespace petiolab::fitting::stagetools {

enum StageId { Screening = 1, Steepest = 2, Ccd = 3, Confirmation = 4 };  // 5, 6: validation
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The distinct virtual tests among the targets, in first-seen order; one run
// of a test serves every target feature of that test.
std::vector<std::size_t> testRepresentatives(const std::vector<CalibrationTarget>& targets);

// Runs `points` (full factor settings, SI) x replicates x tests and returns
// one StageRun per point and replicate. A target a run does not give is NaN;
// unless allowMissing, a target no run gives at all is an error naming why.
CalibrationStage evaluate(RunPool& pool, const ParameterSet& base, const std::vector<CalibrationTarget>& targets,
                          const std::string& preset, int replicates, std::uint64_t seed, int stageId,
                          const std::vector<std::map<std::string, double>>& points,
                          const std::vector<std::vector<double>>& coded, Feedback& feedback,
                          std::vector<SimulationResult>* firstReplicate = nullptr, bool allowMissing = false,
                          int firstPoint = 1, bool oneSeed = false);

// Mean of each target value over the complete replicates of each point (NaN
// where a point has none).
std::vector<std::map<std::string, double>> pointMeans(const CalibrationStage& s, int points,
                                                      const std::vector<CalibrationTarget>& targets);

// True when every point's replicates gave exactly the same values: the
// simulator ignores the seed (a lattice packing), so there is no pure error.
bool replicatesIdentical(const CalibrationStage& s);

// A design's runs as the simulator's named factor values and as coded rows.
struct DesignPoints {
    std::vector<std::map<std::string, double>> points;
    std::vector<std::vector<double>> coded;
};

DesignPoints designPoints(const Design& design, const std::vector<CalibrationFactor>& factors);

void setCodings(Design& design, const std::vector<FactorCoding>& codings);

// The complete runs' coded rows and one target's values (the models' data).
std::vector<std::size_t> completeRuns(const CalibrationStage& s);
Eigen::MatrixXd codedMatrix(const CalibrationStage& s, const std::vector<std::size_t>& rows);
Eigen::VectorXd responseOf(const CalibrationStage& s, const std::vector<std::size_t>& rows, const std::string& id);

// Enough complete runs to fit a model of `terms` coefficients, or a named error.
void requireRuns(const std::vector<std::size_t>& rows, int terms, const CalibrationStage& s, const std::string& what);

// True when a target's value is the same in every run of a stage (up to
// rounding): this stage's factors do not move it, so it has no model here
// (e.g. a slope while only the strengths vary) and is left out of the search.
bool constantResponse(const Eigen::VectorXd& y);

nlohmann::json fitJson(const RegressionFit& fit);

std::map<std::string, double> midValues(const std::vector<CalibrationFactor>& factors);

struct RsmOutcome {
    CalibrationStage stage;
    OptimiserResult solutions;
    ParameterSet optimum;
    double predictedErrorPercent = 0.0;  // combined, of the quadratic surfaces at the optimum
};

// A rotatable central composite design over `factors` (coding units in
// `codings`; every other parameter from `fixed`), a quadratic surface per
// target with its ANOVA, and the optimum toward the target(s) inside the
// design's sphere: the target value itself for one target, the
// Derringer-Suich desirability of all of them for several.
RsmOutcome rsmStage(RunPool& pool, const ParameterSet& fixed, const std::vector<CalibrationFactor>& factors,
                    const std::vector<FactorCoding>& codings, const std::vector<CalibrationTarget>& targets,
                    const CalibrationParams& params, int stageId, const std::string& label, Feedback& feedback);

// A two-level screening: Plackett-Burman when the factors outnumber what the
// CCD takes (screening then chooses), else the full factorial (it only points
// the steepest path; every factor goes on to the CCD).
Design screeningDesign(const CalibrationParams& params, int k);

std::string stageText(const CalibrationParams& p, const std::string& what);

}  // namespace petiolab::fitting::stagetools
