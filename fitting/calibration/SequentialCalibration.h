#pragma once
// The stages of one calibrate() call (Calibration.h), one method each, and
// the state they hand on to each other: screening -> the factors carried on
// -> steepest path (re-screened around its best point while it moves) ->
// central composite designs -> confirmation. Internal to fitting/calibration:
// callers use calibrate(), which runs one of these. The stages must run in
// this order, once, with the seeds calibrate() has always used: a stage's
// runs and their seeds follow from what the earlier stages found.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/Feedback.h"
#include "fitting/calibration/Calibration.h"
#include "fitting/calibration/RunPool.h"
#include "fitting/doe/FactorCoding.h"
#include "fitting/doe/RegressionFit.h"

namespace petiolab::fitting {

class SequentialCalibration {
public:
    // Throws Error for no targets, fewer than two factors, a measured value
    // that is zero or not finite, or a log-scale factor with a range not > 0.
    SequentialCalibration(RunPool& pool, const CalibrationParams& params, Feedback& feedback);

    // Runs every stage; call once.
    CalibrationResult run();

private:
    // 1. Two-level screening at the centre of the ranges.
    void screen();
    // The screening design around `centre` (screening-coded units): the same
    // half-ranges, shifted. Its runs are appended to out.screening; returns the
    // first-order model of every target that moves over it.
    std::map<std::string, RegressionFit> screenAround(const std::vector<double>& centre, int round, Feedback& fb);
    // The factors carried into the steepest path and the CCD (significance,
    // then score), at most maxRsmFactors and at least two.
    void chooseFactors();
    // 2. Steepest path (the method explains the search).
    void steepestPath();
    // One path from the current centre; false when the search ends here.
    bool steepestRound(int round, Feedback& fb);
    // Runs the path's steps s0.. (one batch); true when the path stops.
    bool steepestBatch(int round, int s0, const std::vector<double>& step, int roundStart, Feedback& fb);
    // The steps of one batch that can be run; false when the path left a
    // factor's valid range (the steps before it are still in pts/cs).
    bool pathSteps(int s0, const std::vector<double>& step, std::vector<std::map<std::string, double>>& pts,
                   std::vector<std::vector<double>>& cs) const;
    // The path's analysis, its best step and the warning when it still fell.
    void describePath();
    // 3./4. CCDs around the best step and the optimum of their surfaces.
    void centralCompositeRounds();
    // One CCD's ranges around `centreCoding` (coding units) for the chosen factors.
    void ccdRanges(const std::vector<double>& centreCoding, double alpha, std::vector<CalibrationFactor>& rsmFactors,
                   std::vector<FactorCoding>& rsmCoding) const;
    // 5. Confirmation run at the optimum.
    void confirm();

    RunPool& pool_;
    const CalibrationParams& params_;
    Feedback& feedback_;
    const int k_;          // factors
    const int reps_;       // replicates per design point
    const int stageBase_;  // distinct seeds per stage of a staged calibration
    CalibrationResult out_;
    std::vector<std::string> names_;
    std::vector<FactorCoding> screenCoding_;
    int screenPoints_ = 0;  // screening points run so far (point numbers and seeds go on over the rounds)
    std::map<std::string, RegressionFit> linear_;  // the latest screening's first-order models
    std::vector<double> centre_;                   // the latest screening's centre, screening-coded
    std::vector<int> chosen_;                      // indices into params_.factors
    // Every step of the steepest path, over all its rounds.
    std::vector<std::map<std::string, double>> pathPts_;
    std::vector<std::vector<double>> pathCoded_;
    std::vector<double> pathError_;
    std::vector<int> pathRound_;
    nlohmann::json rounds_ = nlohmann::json::array();
    int best_ = -1;  // the path's best step so far
};

}  // namespace petiolab::fitting
