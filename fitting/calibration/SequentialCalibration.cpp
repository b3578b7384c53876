#include "fitting/calibration/SequentialCalibration.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/SignificantDigits.h"
#include "fitting/calibration/CalibrationStageTools.h"
#include "fitting/doe/CentralComposite.h"
#include "fitting/doe/LenthAnalysis.h"

namespace petiolab::fitting {

using nlohmann::json;
using namespace stagetools;

SequentialCalibration::SequentialCalibration(RunPool& pool, const CalibrationParams& params, Feedback& feedback)
    : pool_(pool),
      params_(params),
      feedback_(feedback),
      k_(static_cast<int>(params.factors.size())),
      reps_(std::max(1, params.replicates)),
      stageBase_(10 * params.stageSeed) {
    if (params_.targets.empty()) throw Error("calibration: no targets");
    if (params_.factors.size() < 2) throw Error("calibration: needs at least two factors");
    for (const auto& t : params_.targets)
        if (!(std::abs(t.measured) > 0.0) || !std::isfinite(t.measured))
            throw Error("target " + t.id() + ": the measured value must be finite and non-zero");
    for (const auto& f : params_.factors) {
        names_.push_back(f.name);
        screenCoding_.push_back(codingOf(f));
    }
}

CalibrationResult SequentialCalibration::run() {
    screen();
    chooseFactors();
    feedback_.throwIfCancelled();
    steepestPath();
    feedback_.throwIfCancelled();
    centralCompositeRounds();
    feedback_.throwIfCancelled();
    confirm();
    feedback_.setProgress(1.0);
    return std::move(out_);
}

std::map<std::string, RegressionFit> SequentialCalibration::screenAround(const std::vector<double>& centre, int round,
                                                                         Feedback& fb) {
    std::vector<FactorCoding> codings = screenCoding_;
    for (int j = 0; j < k_; ++j) {
        const double shift = centre[j] * screenCoding_[j].halfRange();
        codings[j].low += shift;
        codings[j].high += shift;
    }
    Design screen = screeningDesign(params_, k_);
    setCodings(screen, codings);
    DesignPoints d = designPoints(screen, params_.factors);
    for (auto& c : d.coded)
        for (int j = 0; j < k_; ++j) c[j] += centre[j];  // coded in the first round's units
    feedback_.message(stageText(params_, "screening") + (round > 1 ? " (round " + std::to_string(round) + ")" : "") +
                      ": " + screen.kind + ", " + std::to_string(screen.runs()) + " runs x " + std::to_string(reps_) +
                      " replicate(s)");
    CalibrationStage st = evaluate(pool_, params_.base, params_.targets, params_.preset, reps_, params_.seed,
                                   stageBase_ + Screening, d.points, d.coded, fb, nullptr, round > 1, screenPoints_ + 1);
    screenPoints_ += screen.runs();
    if (round == 1) {
        out_.screening = st;
        out_.screening.analysis["design"] = screen;
    } else {
        out_.screening.runs.insert(out_.screening.runs.end(), st.runs.begin(), st.runs.end());
        out_.screening.analysis["rounds"].push_back({{"round", round}, {"centre_coded", centre}, {"design", screen}});
    }
    const auto rows = completeRuns(st);
    requireRuns(rows, k_ + 1, st, stageText(params_, "screening"));
    const Eigen::MatrixXd X = codedMatrix(st, rows);
    std::map<std::string, RegressionFit> fits;
    for (const auto& t : params_.targets) {
        const Eigen::VectorXd ys = responseOf(st, rows, t.id());
        if (constantResponse(ys)) {
            if (round == 1) out_.screening.analysis["not_moved"].push_back(t.id());
            continue;
        }
        fits.emplace(t.id(), RegressionFit::fit(ModelSpec::linear(names_), X, ys));
        if (round == 1) {
            json tj = fitJson(fits.at(t.id()));
            // Lenth needs one value per run of the two-level design.
            try {
                const auto means = pointMeans(st, screen.runs(), params_.targets);
                Eigen::VectorXd ym(screen.runs());
                for (int i = 0; i < screen.runs(); ++i) ym(i) = means[i].at(t.id());
                if (!ym.allFinite()) throw Error("a screening point gave no value");
                const RegressionFit mfit = RegressionFit::fit(ModelSpec::linear(names_), screen.coded, ym);
                tj["lenth"] = LenthAnalysis::ofFit(mfit, {params_.alpha});
            } catch (const Error& e) {
                tj["lenth_error"] = e.message();
            }
            out_.screening.analysis["targets"][t.id()] = tj;
        }
    }
    if (fits.empty())
        throw Error("calibration, " + stageText(params_, "screening") + ": no target changes over the design");
    return fits;
}

void SequentialCalibration::screen() {
    centre_.assign(k_, 0.0);
    {
        SubFeedback fb(feedback_, 0.0, 0.3);
        linear_ = screenAround(centre_, 1, fb);
    }
    out_.screening.name = "screening";
    if (reps_ > 1 && replicatesIdentical(out_.screening))
        out_.warnings.push_back("the replicates gave identical results (the simulator ignores the seed, e.g. a lattice "
                                "packing), so they supply no pure error; use a random packing for replicates");
    out_.screening.codedFactors = names_;
}

void SequentialCalibration::chooseFactors() {
    std::vector<double> score(k_, 0.0);
    std::vector<bool> isSignificant(k_, false);
    for (const auto& [id, fit] : linear_) {
        const json& tj = out_.screening.analysis["targets"][id];
        if (tj.contains("lenth"))
            for (int j = 0; j < k_; ++j)
                if (tj["lenth"]["effects"][j].value("exceeds_me", false)) isSignificant[j] = true;
        for (int j = 0; j < k_; ++j) {
            const CoefficientRow& row = fit.coefficients()[j + 1];
            if (std::isfinite(row.p) && row.p < params_.alpha) isSignificant[j] = true;
            const double sc = std::isfinite(row.t) ? std::abs(row.t) : std::abs(row.coef);
            score[j] = std::max(score[j], sc);
        }
    }
    std::vector<int> order(k_);
    for (int j = 0; j < k_; ++j) order[j] = j;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        if (isSignificant[a] != isSignificant[b]) return bool(isSignificant[a]);
        return score[a] > score[b];
    });
    for (int j : order)
        if (isSignificant[j] && static_cast<int>(chosen_.size()) < params_.maxRsmFactors) chosen_.push_back(j);
    if (chosen_.size() < 2) {
        out_.warnings.push_back(stageText(params_, "screening") +
                                " found fewer than two significant factors; the CCD uses the two largest effects");
        for (int j : order)
            if (chosen_.size() < 2 && std::find(chosen_.begin(), chosen_.end(), j) == chosen_.end()) chosen_.push_back(j);
    }
    for (int j : chosen_) out_.significant.push_back(names_[j]);
    out_.screening.analysis["significant"] = out_.significant;
}

// 2. Steepest path: down the gradient of sum w ln(y_i / T_i)^2 through the
// first-order models at the design's centre. On log ratios a response 3x
// too high and one 3x too low pull equally (on relative errors the first
// would pull 9x harder and the path would end with the second still 3x
// off). It goes on, batch by batch, while the combined error keeps falling
// (past the screening range: that is what the path is for); when it has
// moved and the error is still above steepestDoneBelowPercent, a new
// screening around its best point gives a new direction (sequential
// steepest descent), up to steepestRounds paths.
void SequentialCalibration::steepestPath() {
    SubFeedback fb(feedback_, 0.3, 0.5);
    for (int round = 1; round <= std::max(1, params_.steepestRounds); ++round)
        if (!steepestRound(round, fb)) break;
    describePath();
}

bool SequentialCalibration::steepestRound(int round, Feedback& fb) {
    if (round > 1) {
        centre_ = pathCoded_[static_cast<std::size_t>(best_)];
        linear_ = screenAround(centre_, round, fb);
    }
    std::vector<double> grad(k_, 0.0);
    for (const auto& t : params_.targets) {
        if (!linear_.count(t.id())) continue;
        const RegressionFit& fit = linear_.at(t.id());
        const double y0 = fit.beta()(0);
        if (!(y0 / t.measured > 0.0)) continue;  // a sign change: no log ratio
        for (int j : chosen_) grad[j] += 2.0 * t.weight * std::log(y0 / t.measured) / y0 * fit.beta()(j + 1);
    }
    double gmax = 0.0;
    for (double g : grad) gmax = std::max(gmax, std::abs(g));
    if (!(gmax > 0.0)) {
        if (round == 1) throw Error("calibration: the screening models give no direction that reduces the error");
        return false;
    }
    std::vector<double> step(k_, 0.0);
    for (int j : chosen_) step[j] = -grad[j] / gmax * params_.steepestStep;
    rounds_.push_back({{"round", round}, {"centre_coded", centre_}, {"gradient_coded", grad}, {"step_coded", step}});
    const int roundStart = static_cast<int>(pathPts_.size());
    bool stop = false;
    // Round 1 starts at its centre (step 0); later rounds at step 1 (their
    // centre is the previous best point, already run).
    for (int s0 = round == 1 ? 0 : 1; !stop && s0 <= params_.steepestMaxSteps; s0 += std::max(1, params_.steepestBatch))
        stop = steepestBatch(round, s0, step, roundStart, fb);
    if (best_ < 0) throw Error("calibration: no step of the steepest path gave every target");
    const bool moved = best_ >= roundStart && (round == 1 ? best_ > 0 : true);
    if (!moved || pathError_[static_cast<std::size_t>(best_)] < params_.steepestDoneBelowPercent) return false;
    return true;
}

bool SequentialCalibration::pathSteps(int s0, const std::vector<double>& step,
                                      std::vector<std::map<std::string, double>>& pts,
                                      std::vector<std::vector<double>>& cs) const {
    for (int s = s0; s < s0 + std::max(1, params_.steepestBatch) && s <= params_.steepestMaxSteps; ++s) {
        std::map<std::string, double> pt = midValues(params_.factors);
        std::vector<double> c(k_, 0.0);
        bool valid = true;
        for (int j = 0; j < k_; ++j) {
            c[j] = centre_[j] + s * step[j];
            pt[names_[j]] = parameterValue(params_.factors[j], screenCoding_[j].toActual(c[j]));
            // A linear-scale factor with a positive range (a stiffness) cannot go negative.
            if (!params_.factors[j].logScale && params_.factors[j].low > 0.0 && !(pt[names_[j]] > 0.0))
                valid = false;
        }
        if (!valid) return false;
        pts.push_back(pt);
        cs.push_back(c);
    }
    return true;
}

bool SequentialCalibration::steepestBatch(int round, int s0, const std::vector<double>& step, int roundStart,
                                          Feedback& fb) {
    std::vector<std::map<std::string, double>> pts;
    std::vector<std::vector<double>> cs;
    bool stop = !pathSteps(s0, step, pts, cs);
    if (pts.empty()) return true;
    feedback_.message(stageText(params_, "steepest path") + (round > 1 ? " (round " + std::to_string(round) + ")" : "") +
                      ": steps " + std::to_string(s0) + "-" + std::to_string(s0 + static_cast<int>(pts.size()) - 1));
    // Point numbers (and seeds) continue over the batches.
    CalibrationStage batch = evaluate(pool_, params_.base, params_.targets, params_.preset, reps_, params_.seed,
                                      stageBase_ + Steepest, pts, cs, fb, nullptr, true,
                                      static_cast<int>(pathPts_.size()) + 1);
    pathPts_.insert(pathPts_.end(), pts.begin(), pts.end());
    pathCoded_.insert(pathCoded_.end(), cs.begin(), cs.end());
    pathRound_.insert(pathRound_.end(), pts.size(), round);
    out_.steepest.runs.insert(out_.steepest.runs.end(), batch.runs.begin(), batch.runs.end());
    if (batch.analysis.contains("runs_without_a_value"))
        for (const auto& e : batch.analysis["runs_without_a_value"])
            out_.steepest.analysis["runs_without_a_value"].push_back(e);
    const auto means = pointMeans(out_.steepest, static_cast<int>(pathPts_.size()), params_.targets);
    pathError_.clear();
    for (const auto& m : means) pathError_.push_back(combinedErrorPercent(params_.targets, m));
    for (std::size_t s = 0; s < pathError_.size(); ++s)
        if (std::isfinite(pathError_[s]) && (best_ < 0 || pathError_[s] < pathError_[static_cast<std::size_t>(best_)]))
            best_ = static_cast<int>(s);
    // Stop once a step of this round is worse than the best so far (the
    // error has turned), or gave no value (the path left what the model can run).
    for (std::size_t s = static_cast<std::size_t>(roundStart); s < pathError_.size(); ++s)
        if (static_cast<int>(s) > best_ &&
            (!std::isfinite(pathError_[s]) || pathError_[s] > pathError_[static_cast<std::size_t>(best_)]))
            stop = true;
    return stop;
}

void SequentialCalibration::describePath() {
    out_.steepest.name = "steepest";
    out_.steepest.codedFactors = names_;
    json steps = json::array();
    const auto means = pointMeans(out_.steepest, static_cast<int>(pathPts_.size()), params_.targets);
    for (std::size_t s = 0; s < pathPts_.size(); ++s)
        steps.push_back({{"step", s}, {"round", pathRound_[s]}, {"coded", pathCoded_[s]}, {"actual", pathPts_[s]},
                         {"mean", means[s]}, {"error_percent", pathError_[s]}});
    out_.steepest.analysis["rounds"] = rounds_;
    out_.steepest.analysis["gradient_coded"] = rounds_.front()["gradient_coded"];
    out_.steepest.analysis["step_coded"] = rounds_.front()["step_coded"];
    out_.steepest.analysis["steps"] = steps;
    out_.steepest.analysis["best_step"] = best_;
    out_.steepest.analysis["best_error_percent"] = pathError_[static_cast<std::size_t>(best_)];
    const bool beyond = std::any_of(pathCoded_[static_cast<std::size_t>(best_)].begin(),
                                    pathCoded_[static_cast<std::size_t>(best_)].end(),
                                    [](double c) { return std::abs(c) > 1.0 + 1e-9; });
    out_.steepest.analysis["best_step_outside_screening_range"] = beyond;
    if (best_ == static_cast<int>(pathPts_.size()) - 1 && pathPts_.size() > 1 &&
        static_cast<int>(rounds_.size()) == std::max(1, params_.steepestRounds))
        out_.warnings.push_back(stageText(params_, "steepest path") +
                                ": the error still fell at its last step; the optimum may lie beyond");
}

void SequentialCalibration::ccdRanges(const std::vector<double>& centreCoding, double alpha,
                                      std::vector<CalibrationFactor>& rsmFactors,
                                      std::vector<FactorCoding>& rsmCoding) const {
    for (std::size_t c = 0; c < chosen_.size(); ++c) {
        const int j = chosen_[c];
        const FactorCoding& screenC = screenCoding_[static_cast<std::size_t>(j)];
        double half = params_.ccdHalfRange * screenC.halfRange();
        const CalibrationFactor& f = params_.factors[static_cast<std::size_t>(j)];
        if (!f.logScale && f.low > 0.0 && centreCoding[c] - alpha * half <= 0.0) half = 0.9 * centreCoding[c] / alpha;
        rsmCoding.push_back({f.name, centreCoding[c] - half, centreCoding[c] + half});
        CalibrationFactor g = f;
        g.low = parameterValue(f, centreCoding[c] - half);
        g.high = parameterValue(f, centreCoding[c] + half);
        rsmFactors.push_back(g);
    }
}

// 3. Rotatable CCD around the best step, 4. quadratic surfaces and the
// optimum toward the target(s); when the optimum lies on the design's
// sphere, a new CCD around it (up to ccdRounds designs).
void SequentialCalibration::centralCompositeRounds() {
    CentralCompositeParams cp;
    cp.factors = static_cast<int>(chosen_.size());
    const double alpha = ccdAlpha(cp);
    // Centre of each chosen factor in coding units; the others stay where
    // the best step put them.
    std::vector<double> centreCoding;
    for (int j : chosen_)
        centreCoding.push_back(screenCoding_[static_cast<std::size_t>(j)].toActual(pathCoded_[static_cast<std::size_t>(best_)][j]));
    ParameterSet fixed = params_.base;
    for (const auto& [name, v] : pathPts_[static_cast<std::size_t>(best_)]) fixed.values[name] = v;
    json ccdRounds = json::array();
    int ccdPoints = 0;
    const int maxRounds = std::max(1, params_.ccdRounds);
    for (int round = 1; round <= maxRounds; ++round) {
        std::vector<CalibrationFactor> rsmFactors;
        std::vector<FactorCoding> rsmCoding;
        ccdRanges(centreCoding, alpha, rsmFactors, rsmCoding);
        SubFeedback fc(feedback_, 0.5 + 0.4 * (round - 1) / maxRounds, 0.5 + 0.4 * round / maxRounds);
        CalibrationParams pr = params_;
        RsmOutcome o = rsmStage(pool_, fixed, rsmFactors, rsmCoding, params_.targets, pr, stageBase_ + Ccd + 100 * (round - 1),
                                stageText(params_, "central composite design") +
                                    (round > 1 ? " (round " + std::to_string(round) + ")" : ""),
                                fc);
        for (auto& run : o.stage.runs) run.point += ccdPoints;
        ccdPoints += static_cast<int>(o.stage.runs.size());
        const bool boundary = o.solutions.solutions.front().onBoundary;
        // On the sphere, but already within ccdDoneBelowPercent (inside the
        // lab's scatter): another design would buy nothing measurable.
        const bool closeEnough = boundary && o.predictedErrorPercent < params_.ccdDoneBelowPercent;
        ccdRounds.push_back({{"round", round},
                             {"centre", centreCoding},
                             {"optimum_on_boundary", boundary},
                             {"predicted_error_percent", o.predictedErrorPercent}});
        out_.ccd.runs.insert(out_.ccd.runs.end(), o.stage.runs.begin(), o.stage.runs.end());
        o.stage.runs.clear();
        out_.ccd.analysis = o.stage.analysis;
        out_.ccd.codedFactors = o.stage.codedFactors;
        out_.ccdCoding = rsmCoding;
        out_.ccdFactors = rsmFactors;
        out_.solutions = std::move(o.solutions);
        out_.optimum = std::move(o.optimum);
        if (!boundary) break;
        if (closeEnough) {
            ccdRounds.back()["not_designed_again"] = "the optimum lies on the design's sphere, but its predicted error is below " +
                                                     significantDigits(params_.ccdDoneBelowPercent) + " %";
            break;
        }
        // Re-centre on the optimum (coding units) and design again.
        for (std::size_t c = 0; c < chosen_.size(); ++c) centreCoding[c] = out_.solutions.solutions.front().actual[c];
        if (round < maxRounds)
            out_.warnings.push_back(stageText(params_, "central composite design") + " round " + std::to_string(round) +
                                    ": the optimum lies on the design's sphere; designing again around it");
        else
            out_.warnings.push_back(stageText(params_, "central composite design") +
                                    ": the optimum still lies on the design's sphere after " +
                                    std::to_string(maxRounds) + " designs");
    }
    out_.ccd.analysis["rounds"] = ccdRounds;
    out_.ccd.name = "ccd";
}

void SequentialCalibration::confirm() {
    {
        SubFeedback fb(feedback_, 0.9, 1.0);
        out_.confirmation = runAt(pool_, out_.optimum, params_.targets, params_.preset, reps_, params_.seed,
                                  stageBase_ + Confirmation, fb, &out_.confirmationRuns, /*allowMissing=*/true);
    }
    out_.confirmation.name = "confirmation";
    for (std::size_t ti : testRepresentatives(params_.targets)) out_.confirmationTests.push_back(params_.targets[ti].test);
    const auto conf = pointMeans(out_.confirmation, 1, params_.targets).front();
    out_.confirmed = conf;
    for (const auto& t : params_.targets) {
        const double v = conf.count(t.id()) ? conf.at(t.id()) : kNaN;
        out_.confirmedErrorPercent[t.id()] = std::abs(t.measured - v) / std::abs(t.measured) * 100.0;
        if (!std::isfinite(v))
            out_.warnings.push_back("the confirmation run at the optimum gives no " + t.id() +
                                    (out_.confirmation.analysis.contains("runs_without_a_value")
                                         ? " (" + out_.confirmation.analysis["runs_without_a_value"].front().value("why", std::string()) + ")"
                                         : std::string()));
    }
    out_.confirmedCombinedErrorPercent = combinedErrorPercent(params_.targets, conf);
}

}  // namespace petiolab::fitting
