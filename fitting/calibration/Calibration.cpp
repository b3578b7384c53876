#include "fitting/calibration/Calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/Error.h"
#include "core/SignificantDigits.h"
#include "fitting/doe/CentralComposite.h"
#include "fitting/doe/LenthAnalysis.h"
#include "fitting/doe/PlackettBurman.h"
#include "fitting/doe/RegressionAnova.h"
#include "fitting/doe/RegressionFit.h"
#include "fitting/doe/TwoLevelFactorial.h"

namespace petiolab::fitting {

namespace {

using nlohmann::json;

enum StageId { Screening = 1, Steepest = 2, Ccd = 3, Confirmation = 4 };  // 5, 6: validation
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The distinct virtual tests among the targets, in first-seen order; one run
// of a test serves every target feature of that test.
std::vector<std::size_t> testRepresentatives(const std::vector<CalibrationTarget>& targets) {
    std::vector<std::size_t> reps;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < targets.size(); ++i)
        if (seen.insert(targets[i].test).second) reps.push_back(i);
    return reps;
}

// Why a run gives no value for a target: what it does report, and its warnings.
std::string whyMissing(const SimulationResult& r, const CalibrationTarget& t) {
    std::string known, why;
    for (const auto& [k, v] : r.features) known += (known.empty() ? "" : ", ") + k;
    for (const auto& w : r.warnings) why += "; " + w;
    return "target " + t.id() + ": the simulator reports no feature '" + t.feature + "' (it has: " + known + ")" + why;
}

double featureOf(const SimulationResult& r, const CalibrationTarget& t) {
    const auto it = r.features.find(t.feature);
    return it == r.features.end() ? kNaN : it->second;
}

// Runs `points` (full factor settings, SI) x replicates x tests and returns
// one StageRun per point and replicate. A target a run does not give is NaN;
// unless allowMissing, a target no run gives at all is an error naming why.
CalibrationStage evaluate(RunPool& pool, const ParameterSet& base, const std::vector<CalibrationTarget>& targets,
                          const std::string& preset, int replicates, std::uint64_t seed, int stageId,
                          const std::vector<std::map<std::string, double>>& points,
                          const std::vector<std::vector<double>>& coded, Feedback& feedback,
                          std::vector<SimulationResult>* firstReplicate = nullptr, bool allowMissing = false,
                          int firstPoint = 1, bool oneSeed = false) {
    const auto reps = testRepresentatives(targets);
    std::vector<SimulationRequest> requests;
    for (std::size_t p = 0; p < points.size(); ++p)
        for (int r = 0; r < replicates; ++r)
            for (std::size_t ti : reps) {
                SimulationRequest q = targets[ti].request;
                q.parameters = base;
                for (const auto& [name, v] : points[p]) q.parameters.values[name] = v;
                q.seed = runSeed(seed, stageId, oneSeed ? 1 : static_cast<int>(p) + firstPoint, r);
                q.preset = preset;
                requests.push_back(std::move(q));
            }
    const auto results = pool.run(requests, feedback);
    CalibrationStage stage;
    std::map<std::string, std::string> missing;  // target id -> why, from its first run without it
    std::set<std::string> seenOnce;
    std::size_t k = 0;
    for (std::size_t p = 0; p < points.size(); ++p)
        for (int r = 0; r < replicates; ++r) {
            StageRun run;
            run.point = static_cast<int>(p) + firstPoint;
            run.replicate = r;
            run.seed = runSeed(seed, stageId, oneSeed ? 1 : run.point, r);
            run.coded = coded.empty() ? std::vector<double>{} : coded[p];
            run.actual = points[p];
            for (std::size_t ti : reps) {
                const SimulationResult& res = results[k++];
                if (firstReplicate && r == 0) firstReplicate->push_back(res);
                for (const auto& t : targets) {
                    if (t.test != targets[ti].test) continue;
                    const double v = featureOf(res, t);
                    run.values[t.id()] = v;
                    if (std::isfinite(v)) seenOnce.insert(t.id());
                    else missing.emplace(t.id(), whyMissing(res, t));
                }
            }
            run.errorPercent = combinedErrorPercent(targets, run.values);
            stage.runs.push_back(std::move(run));
        }
    if (!allowMissing)
        for (const auto& t : targets)
            if (!seenOnce.count(t.id())) throw Error(missing.count(t.id()) ? missing[t.id()] : "target " + t.id() + ": no run");
    json excluded = json::array();
    for (const auto& run : stage.runs)
        for (const auto& [id, v] : run.values)
            if (!std::isfinite(v)) {
                excluded.push_back({{"point", run.point}, {"replicate", run.replicate}, {"target", id},
                                    {"why", missing.count(id) ? missing[id] : "no value"}});
                break;
            }
    if (!excluded.empty()) stage.analysis["runs_without_a_value"] = excluded;
    return stage;
}

bool complete(const StageRun& r) {
    for (const auto& [id, v] : r.values)
        if (!std::isfinite(v)) return false;
    return true;
}

// Mean of each target value over the complete replicates of each point (NaN
// where a point has none).
std::vector<std::map<std::string, double>> pointMeans(const CalibrationStage& s, int points,
                                                      const std::vector<CalibrationTarget>& targets) {
    std::vector<std::map<std::string, double>> m(points);
    std::vector<int> n(points, 0);
    for (const auto& r : s.runs) {
        if (!complete(r)) continue;
        for (const auto& [id, v] : r.values) m[r.point - 1][id] += v;
        ++n[r.point - 1];
    }
    for (int p = 0; p < points; ++p) {
        if (n[p] == 0)
            for (const auto& t : targets) m[p][t.id()] = kNaN;
        for (auto& [id, v] : m[p]) v /= std::max(1, n[p]);
    }
    return m;
}

// True when every point's replicates gave exactly the same values: the
// simulator ignores the seed (a lattice packing), so there is no pure error.
bool replicatesIdentical(const CalibrationStage& s) {
    std::map<int, std::map<std::string, double>> firstOf;
    bool anyReplicate = false;
    for (const auto& r : s.runs) {
        auto [it, inserted] = firstOf.emplace(r.point, r.values);
        if (inserted) continue;
        anyReplicate = true;
        if (it->second != r.values) return false;
    }
    return anyReplicate;
}

// A design's runs as the simulator's named factor values and as coded rows.
struct DesignPoints {
    std::vector<std::map<std::string, double>> points;
    std::vector<std::vector<double>> coded;
};

DesignPoints designPoints(const Design& design, const std::vector<CalibrationFactor>& factors) {
    DesignPoints d;
    const Eigen::MatrixXd act = design.actual();
    for (int i = 0; i < design.runs(); ++i) {
        std::map<std::string, double> p;
        std::vector<double> c;
        for (int j = 0; j < static_cast<int>(factors.size()); ++j) {  // the factors set by setFactors
            p[factors[j].name] = parameterValue(factors[j], act(i, j));
            c.push_back(design.coded(i, j));
        }
        d.points.push_back(std::move(p));
        d.coded.push_back(std::move(c));
    }
    return d;
}

void setCodings(Design& design, const std::vector<FactorCoding>& codings) {
    std::vector<std::string> names;
    std::vector<double> low, high;
    for (const auto& c : codings) {
        names.push_back(c.name);
        low.push_back(c.low);
        high.push_back(c.high);
    }
    design.setFactors(names, low, high);
}

// The complete runs' coded rows and one target's values (the models' data).
std::vector<std::size_t> completeRuns(const CalibrationStage& s) {
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < s.runs.size(); ++i)
        if (complete(s.runs[i])) rows.push_back(i);
    return rows;
}

Eigen::MatrixXd codedMatrix(const CalibrationStage& s, const std::vector<std::size_t>& rows) {
    Eigen::MatrixXd X(static_cast<int>(rows.size()), static_cast<int>(s.runs.front().coded.size()));
    for (int i = 0; i < X.rows(); ++i)
        for (int j = 0; j < X.cols(); ++j) X(i, j) = s.runs[rows[i]].coded[j];
    return X;
}

Eigen::VectorXd responseOf(const CalibrationStage& s, const std::vector<std::size_t>& rows, const std::string& id) {
    Eigen::VectorXd y(static_cast<int>(rows.size()));
    for (int i = 0; i < y.size(); ++i) y(i) = s.runs[rows[i]].values.at(id);
    return y;
}

// Enough complete runs to fit a model of `terms` coefficients, or a named error.
void requireRuns(const std::vector<std::size_t>& rows, int terms, const CalibrationStage& s, const std::string& what) {
    if (static_cast<int>(rows.size()) >= terms) return;
    std::string why;
    if (s.analysis.contains("runs_without_a_value") && !s.analysis["runs_without_a_value"].empty())
        why = ": " + s.analysis["runs_without_a_value"].front().value("why", std::string());
    throw Error("calibration, " + what + ": " + std::to_string(rows.size()) + " of " + std::to_string(s.runs.size()) +
                " runs gave every target, " + std::to_string(terms) + " are needed for the model" + why);
}

// True when a target's value is the same in every run of a stage (up to
// rounding): this stage's factors do not move it, so it has no model here
// (e.g. a slope while only the strengths vary) and is left out of the search.
bool constantResponse(const Eigen::VectorXd& y) {
    const double scale = std::max(y.cwiseAbs().maxCoeff(), 1e-300);
    return (y.maxCoeff() - y.minCoeff()) <= 1e-9 * scale;
}

json fitJson(const RegressionFit& fit) {
    json j = fit;
    j.erase("diagnostics");
    j["anova"] = RegressionAnova::of(fit);
    return j;
}

std::map<std::string, double> midValues(const std::vector<CalibrationFactor>& factors) {
    std::map<std::string, double> m;
    for (const auto& f : factors) m[f.name] = f.mid();
    return m;
}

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
                    const CalibrationParams& params, int stageId, const std::string& label, Feedback& feedback) {
    RsmOutcome out;
    const int reps = std::max(1, params.replicates);
    CentralCompositeParams cp;
    cp.factors = static_cast<int>(factors.size());
    cp.centerPoints = params.ccdCenterPoints;
    const double alpha = ccdAlpha(cp);
    std::vector<std::string> names;
    for (const auto& f : factors) names.push_back(f.name);
    Design ccd = centralComposite(cp);
    setCodings(ccd, codings);
    {
        const DesignPoints d = designPoints(ccd, factors);
        feedback.message(label + ": " + std::to_string(ccd.runs()) + " runs x " + std::to_string(reps) +
                         " replicate(s)");
        out.stage = evaluate(pool, fixed, targets, params.preset, reps, params.seed, stageId, d.points, d.coded, feedback);
    }
    out.stage.codedFactors = names;
    out.stage.analysis["design"] = ccd;
    const auto rows = completeRuns(out.stage);
    const ModelSpec quadraticSpec = ModelSpec::quadratic(names);
    requireRuns(rows, 1 + 2 * cp.factors + cp.factors * (cp.factors - 1) / 2, out.stage, label);
    const Eigen::MatrixXd Xc = codedMatrix(out.stage, rows);
    std::vector<RegressionFit> quadratic;
    std::vector<CalibrationTarget> modelled;
    for (const auto& t : targets) {
        const Eigen::VectorXd y = responseOf(out.stage, rows, t.id());
        if (constantResponse(y)) {
            out.stage.analysis["not_moved"].push_back(t.id());
            continue;
        }
        quadratic.push_back(RegressionFit::fit(quadraticSpec, Xc, y));
        modelled.push_back(t);
        out.stage.analysis["targets"][t.id()] = fitJson(quadratic.back());
    }
    if (modelled.empty()) throw Error("calibration, " + label + ": no target changes over the design");

    OptimiserParams op;
    op.goal = OptimiseGoal::Target;
    op.region = RegionShape::Sphere;
    op.radius = alpha;
    op.coding = codings;
    op.seed = params.seed;
    NullFeedback quiet;
    if (modelled.size() == 1) {
        op.target = modelled.front().measured;
        out.solutions = ResponseOptimiser::optimise(quadratic.front(), op, quiet);
    } else {
        std::vector<const RegressionFit*> fits;
        std::vector<DesirabilitySpec> specs;
        for (std::size_t i = 0; i < modelled.size(); ++i) {
            const auto& t = modelled[i];
            const Eigen::VectorXd& y = quadratic[i].response();
            const double range = std::max(y.maxCoeff() - y.minCoeff(), 1e-12 * std::abs(t.measured));
            DesirabilitySpec d;
            d.goal = DesirabilityGoal::Target;
            // Limits wide enough that d > 0 over the whole region: the
            // optimiser needs a slope to climb even far from the target.
            d.low = std::min(t.measured, y.minCoeff()) - range;
            d.high = std::max(t.measured, y.maxCoeff()) + range;
            d.target = t.measured;
            d.importance = t.weight;
            fits.push_back(&quadratic[i]);
            specs.push_back(d);
        }
        out.solutions = ResponseOptimiser::optimiseDesirability(fits, specs, op, quiet);
    }
    if (out.solutions.solutions.empty()) throw Error("calibration: the optimiser found no solution (" + label + ")");
    out.optimum = fixed;
    out.optimum.name = "calibrated";
    const auto& top = out.solutions.solutions.front();
    for (std::size_t j = 0; j < factors.size(); ++j)
        out.optimum.values[factors[j].name] = parameterValue(factors[j], top.actual[j]);
    std::map<std::string, double> predicted;
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(top.coded.data(), static_cast<Eigen::Index>(top.coded.size()));
    for (std::size_t i = 0; i < modelled.size(); ++i) predicted[modelled[i].id()] = quadratic[i].predict(x);
    out.predictedErrorPercent = combinedErrorPercent(modelled, predicted);
    return out;
}

// A two-level screening: Plackett-Burman when the factors outnumber what the
// CCD takes (screening then chooses), else the full factorial (it only points
// the steepest path; every factor goes on to the CCD).
Design screeningDesign(const CalibrationParams& params, int k) {
    if (k > params.maxRsmFactors) {
        int runs = params.screeningRuns;
        if (runs < k + 1) runs = 4 * ((k + 4) / 4);  // the smallest size that holds k columns
        return plackettBurman({runs, k, 0, false});
    }
    return twoLevelFactorial({k, 0, {}, 0, 0});
}

std::string stageText(const CalibrationParams& p, const std::string& what) {
    return p.label.empty() ? what : p.label + " " + what;
}

}  // namespace

FactorCoding codingOf(const CalibrationFactor& f) {
    if (f.logScale) {
        if (!(f.low > 0.0) || !(f.high > 0.0))
            throw Error("factor " + f.name + ": a log-scale range must be positive");
        return {f.name, std::log10(f.low), std::log10(f.high)};
    }
    return {f.name, f.low, f.high};
}

double parameterValue(const CalibrationFactor& f, double codingValue) {
    return f.logScale ? std::pow(10.0, codingValue) : codingValue;
}

double combinedErrorPercent(const std::vector<CalibrationTarget>& targets,
                            const std::map<std::string, double>& simulated) {
    double sum = 0.0, wsum = 0.0;
    for (const auto& t : targets) {
        const auto it = simulated.find(t.id());
        if (it == simulated.end() || !std::isfinite(it->second)) continue;
        const double rf = std::abs(t.measured - it->second) / std::abs(t.measured) * 100.0;
        sum += t.weight * rf * rf;
        wsum += t.weight;
    }
    return wsum > 0.0 ? std::sqrt(sum / wsum) : kNaN;
}

std::uint64_t runSeed(std::uint64_t base, int stage, int point, int replicate) {
    auto mix = [](std::uint64_t z) {
        z += 0x9e3779b97f4a7c15ull;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    };
    std::uint64_t h = mix(base);
    h = mix(h ^ static_cast<std::uint64_t>(stage));
    h = mix(h ^ static_cast<std::uint64_t>(point));
    h = mix(h ^ static_cast<std::uint64_t>(replicate));
    return h == 0 ? 1 : h;
}

CalibrationStage runAt(RunPool& pool, const ParameterSet& parameters, const std::vector<CalibrationTarget>& targets,
                       const std::string& preset, int replicates, std::uint64_t seed, int stageId,
                       Feedback& feedback, std::vector<SimulationResult>* firstReplicateResults, bool allowMissing) {
    return evaluate(pool, parameters, targets, preset, std::max(1, replicates), seed, stageId, {{}}, {}, feedback,
                    firstReplicateResults, allowMissing);
}

CalibrationStage evaluateAtOneSeed(RunPool& pool, const ParameterSet& base, const std::vector<CalibrationTarget>& targets,
                                   const std::string& preset, std::uint64_t seed, int stageId,
                                   const std::vector<std::map<std::string, double>>& points, Feedback& feedback,
                                   std::vector<SimulationResult>* runs) {
    return evaluate(pool, base, targets, preset, 1, seed, stageId, points, {}, feedback, runs, true, 1, true);
}

CalibrationResult calibrate(RunPool& pool, const CalibrationParams& params, Feedback& feedback) {
    if (params.targets.empty()) throw Error("calibration: no targets");
    if (params.factors.size() < 2) throw Error("calibration: needs at least two factors");
    for (const auto& t : params.targets)
        if (!(std::abs(t.measured) > 0.0) || !std::isfinite(t.measured))
            throw Error("target " + t.id() + ": the measured value must be finite and non-zero");
    const int k = static_cast<int>(params.factors.size());
    const int reps = std::max(1, params.replicates);
    const int stageBase = 10 * params.stageSeed;  // distinct seeds per stage of a staged calibration
    CalibrationResult out;
    std::vector<std::string> names;
    std::vector<FactorCoding> screenCoding;
    for (const auto& f : params.factors) {
        names.push_back(f.name);
        screenCoding.push_back(codingOf(f));
    }

    // The screening design around `centre` (screening-coded units): the same
    // half-ranges, shifted. Its runs are appended to out.screening; returns the
    // first-order model of every target that moves over it.
    int screenPoints = 0;
    std::map<std::string, RegressionFit> linear;
    auto screenAround = [&](const std::vector<double>& centre, int round, Feedback& fb) {
        std::vector<FactorCoding> codings = screenCoding;
        for (int j = 0; j < k; ++j) {
            const double shift = centre[j] * screenCoding[j].halfRange();
            codings[j].low += shift;
            codings[j].high += shift;
        }
        Design screen = screeningDesign(params, k);
        setCodings(screen, codings);
        DesignPoints d = designPoints(screen, params.factors);
        for (auto& c : d.coded)
            for (int j = 0; j < k; ++j) c[j] += centre[j];  // coded in the first round's units
        feedback.message(stageText(params, "screening") + (round > 1 ? " (round " + std::to_string(round) + ")" : "") +
                         ": " + screen.kind + ", " + std::to_string(screen.runs()) + " runs x " + std::to_string(reps) +
                         " replicate(s)");
        CalibrationStage st = evaluate(pool, params.base, params.targets, params.preset, reps, params.seed,
                                       stageBase + Screening, d.points, d.coded, fb, nullptr, round > 1, screenPoints + 1);
        screenPoints += screen.runs();
        if (round == 1) {
            out.screening = st;
            out.screening.analysis["design"] = screen;
        } else {
            out.screening.runs.insert(out.screening.runs.end(), st.runs.begin(), st.runs.end());
            out.screening.analysis["rounds"].push_back({{"round", round}, {"centre_coded", centre}, {"design", screen}});
        }
        const auto rows = completeRuns(st);
        requireRuns(rows, k + 1, st, stageText(params, "screening"));
        const Eigen::MatrixXd X = codedMatrix(st, rows);
        std::map<std::string, RegressionFit> fits;
        for (const auto& t : params.targets) {
            const Eigen::VectorXd ys = responseOf(st, rows, t.id());
            if (constantResponse(ys)) {
                if (round == 1) out.screening.analysis["not_moved"].push_back(t.id());
                continue;
            }
            fits.emplace(t.id(), RegressionFit::fit(ModelSpec::linear(names), X, ys));
            if (round == 1) {
                json tj = fitJson(fits.at(t.id()));
                // Lenth needs one value per run of the two-level design.
                try {
                    const auto means = pointMeans(st, screen.runs(), params.targets);
                    Eigen::VectorXd ym(screen.runs());
                    for (int i = 0; i < screen.runs(); ++i) ym(i) = means[i].at(t.id());
                    if (!ym.allFinite()) throw Error("a screening point gave no value");
                    const RegressionFit mfit = RegressionFit::fit(ModelSpec::linear(names), screen.coded, ym);
                    tj["lenth"] = LenthAnalysis::ofFit(mfit, {params.alpha});
                } catch (const Error& e) {
                    tj["lenth_error"] = e.message();
                }
                out.screening.analysis["targets"][t.id()] = tj;
            }
        }
        if (fits.empty())
            throw Error("calibration, " + stageText(params, "screening") + ": no target changes over the design");
        return fits;
    };

    // 1. Two-level screening at the centre of the ranges.
    std::vector<double> centre(k, 0.0);
    {
        SubFeedback fb(feedback, 0.0, 0.3);
        linear = screenAround(centre, 1, fb);
    }
    out.screening.name = "screening";
    if (reps > 1 && replicatesIdentical(out.screening))
        out.warnings.push_back("the replicates gave identical results (the simulator ignores the seed, e.g. a lattice "
                               "packing), so they supply no pure error; use a random packing for replicates");
    out.screening.codedFactors = names;
    std::vector<double> score(k, 0.0);
    std::vector<bool> isSignificant(k, false);
    for (const auto& [id, fit] : linear) {
        const json& tj = out.screening.analysis["targets"][id];
        if (tj.contains("lenth"))
            for (int j = 0; j < k; ++j)
                if (tj["lenth"]["effects"][j].value("exceeds_me", false)) isSignificant[j] = true;
        for (int j = 0; j < k; ++j) {
            const CoefficientRow& row = fit.coefficients()[j + 1];
            if (std::isfinite(row.p) && row.p < params.alpha) isSignificant[j] = true;
            const double sc = std::isfinite(row.t) ? std::abs(row.t) : std::abs(row.coef);
            score[j] = std::max(score[j], sc);
        }
    }
    std::vector<int> order(k);
    for (int j = 0; j < k; ++j) order[j] = j;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        if (isSignificant[a] != isSignificant[b]) return bool(isSignificant[a]);
        return score[a] > score[b];
    });
    std::vector<int> chosen;
    for (int j : order)
        if (isSignificant[j] && static_cast<int>(chosen.size()) < params.maxRsmFactors) chosen.push_back(j);
    if (chosen.size() < 2) {
        out.warnings.push_back(stageText(params, "screening") +
                               " found fewer than two significant factors; the CCD uses the two largest effects");
        for (int j : order)
            if (chosen.size() < 2 && std::find(chosen.begin(), chosen.end(), j) == chosen.end()) chosen.push_back(j);
    }
    for (int j : chosen) out.significant.push_back(names[j]);
    out.screening.analysis["significant"] = out.significant;
    feedback.throwIfCancelled();

    // 2. Steepest path: down the gradient of sum w ln(y_i / T_i)^2 through the
    // first-order models at the design's centre. On log ratios a response 3x
    // too high and one 3x too low pull equally (on relative errors the first
    // would pull 9x harder and the path would end with the second still 3x
    // off). It goes on, batch by batch, while the combined error keeps falling
    // (past the screening range: that is what the path is for); when it has
    // moved and the error is still above steepestDoneBelowPercent, a new
    // screening around its best point gives a new direction (sequential
    // steepest descent), up to steepestRounds paths.
    std::vector<std::map<std::string, double>> pathPts;
    std::vector<std::vector<double>> pathCoded;
    std::vector<double> pathError;
    std::vector<int> pathRound;
    json rounds = json::array();
    int best = -1;
    {
        SubFeedback fb(feedback, 0.3, 0.5);
        auto errorOfPoint = [&](std::size_t s) { return pathError[s]; };
        for (int round = 1; round <= std::max(1, params.steepestRounds); ++round) {
            if (round > 1) {
                centre = pathCoded[static_cast<std::size_t>(best)];
                linear = screenAround(centre, round, fb);
            }
            std::vector<double> grad(k, 0.0);
            for (const auto& t : params.targets) {
                if (!linear.count(t.id())) continue;
                const RegressionFit& fit = linear.at(t.id());
                const double y0 = fit.beta()(0);
                if (!(y0 / t.measured > 0.0)) continue;  // a sign change: no log ratio
                for (int j : chosen) grad[j] += 2.0 * t.weight * std::log(y0 / t.measured) / y0 * fit.beta()(j + 1);
            }
            double gmax = 0.0;
            for (double g : grad) gmax = std::max(gmax, std::abs(g));
            if (!(gmax > 0.0)) {
                if (round == 1) throw Error("calibration: the screening models give no direction that reduces the error");
                break;
            }
            std::vector<double> step(k, 0.0);
            for (int j : chosen) step[j] = -grad[j] / gmax * params.steepestStep;
            rounds.push_back({{"round", round}, {"centre_coded", centre}, {"gradient_coded", grad}, {"step_coded", step}});
            const int roundStart = static_cast<int>(pathPts.size());
            bool stop = false;
            // Round 1 starts at its centre (step 0); later rounds at step 1 (their
            // centre is the previous best point, already run).
            for (int s0 = round == 1 ? 0 : 1; !stop && s0 <= params.steepestMaxSteps;
                 s0 += std::max(1, params.steepestBatch)) {
                std::vector<std::map<std::string, double>> pts;
                std::vector<std::vector<double>> cs;
                for (int s = s0; s < s0 + std::max(1, params.steepestBatch) && s <= params.steepestMaxSteps; ++s) {
                    std::map<std::string, double> pt = midValues(params.factors);
                    std::vector<double> c(k, 0.0);
                    bool valid = true;
                    for (int j = 0; j < k; ++j) {
                        c[j] = centre[j] + s * step[j];
                        pt[names[j]] = parameterValue(params.factors[j], screenCoding[j].toActual(c[j]));
                        // A linear-scale factor with a positive range (a stiffness) cannot go negative.
                        if (!params.factors[j].logScale && params.factors[j].low > 0.0 && !(pt[names[j]] > 0.0))
                            valid = false;
                    }
                    if (!valid) {
                        stop = true;
                        break;
                    }
                    pts.push_back(pt);
                    cs.push_back(c);
                }
                if (pts.empty()) break;
                feedback.message(stageText(params, "steepest path") + (round > 1 ? " (round " + std::to_string(round) + ")" : "") +
                                 ": steps " + std::to_string(s0) + "-" + std::to_string(s0 + static_cast<int>(pts.size()) - 1));
                // Point numbers (and seeds) continue over the batches.
                CalibrationStage batch = evaluate(pool, params.base, params.targets, params.preset, reps, params.seed,
                                                  stageBase + Steepest, pts, cs, fb, nullptr, true,
                                                  static_cast<int>(pathPts.size()) + 1);
                pathPts.insert(pathPts.end(), pts.begin(), pts.end());
                pathCoded.insert(pathCoded.end(), cs.begin(), cs.end());
                pathRound.insert(pathRound.end(), pts.size(), round);
                out.steepest.runs.insert(out.steepest.runs.end(), batch.runs.begin(), batch.runs.end());
                if (batch.analysis.contains("runs_without_a_value"))
                    for (const auto& e : batch.analysis["runs_without_a_value"])
                        out.steepest.analysis["runs_without_a_value"].push_back(e);
                const auto means = pointMeans(out.steepest, static_cast<int>(pathPts.size()), params.targets);
                pathError.clear();
                for (const auto& m : means) pathError.push_back(combinedErrorPercent(params.targets, m));
                const int before = best;
                for (std::size_t s = 0; s < pathError.size(); ++s)
                    if (std::isfinite(pathError[s]) && (best < 0 || pathError[s] < errorOfPoint(static_cast<std::size_t>(best))))
                        best = static_cast<int>(s);
                (void)before;
                // Stop once a step of this round is worse than the best so far (the
                // error has turned), or gave no value (the path left what the model can run).
                for (std::size_t s = static_cast<std::size_t>(roundStart); s < pathError.size(); ++s)
                    if (static_cast<int>(s) > best &&
                        (!std::isfinite(pathError[s]) || pathError[s] > pathError[static_cast<std::size_t>(best)]))
                        stop = true;
            }
            if (best < 0) throw Error("calibration: no step of the steepest path gave every target");
            const bool moved = best >= roundStart && (round == 1 ? best > 0 : true);
            if (!moved || pathError[static_cast<std::size_t>(best)] < params.steepestDoneBelowPercent) break;
        }
        out.steepest.name = "steepest";
        out.steepest.codedFactors = names;
        json steps = json::array();
        const auto means = pointMeans(out.steepest, static_cast<int>(pathPts.size()), params.targets);
        for (std::size_t s = 0; s < pathPts.size(); ++s)
            steps.push_back({{"step", s}, {"round", pathRound[s]}, {"coded", pathCoded[s]}, {"actual", pathPts[s]},
                             {"mean", means[s]}, {"error_percent", pathError[s]}});
        out.steepest.analysis["rounds"] = rounds;
        out.steepest.analysis["gradient_coded"] = rounds.front()["gradient_coded"];
        out.steepest.analysis["step_coded"] = rounds.front()["step_coded"];
        out.steepest.analysis["steps"] = steps;
        out.steepest.analysis["best_step"] = best;
        out.steepest.analysis["best_error_percent"] = pathError[static_cast<std::size_t>(best)];
        const bool beyond = std::any_of(pathCoded[static_cast<std::size_t>(best)].begin(),
                                        pathCoded[static_cast<std::size_t>(best)].end(),
                                        [](double c) { return std::abs(c) > 1.0 + 1e-9; });
        out.steepest.analysis["best_step_outside_screening_range"] = beyond;
        if (best == static_cast<int>(pathPts.size()) - 1 && pathPts.size() > 1 &&
            static_cast<int>(rounds.size()) == std::max(1, params.steepestRounds))
            out.warnings.push_back(stageText(params, "steepest path") +
                                   ": the error still fell at its last step; the optimum may lie beyond");
    }
    feedback.throwIfCancelled();

    // 3. Rotatable CCD around the best step, 4. quadratic surfaces and the
    // optimum toward the target(s); when the optimum lies on the design's
    // sphere, a new CCD around it (up to ccdRounds designs).
    {
        CentralCompositeParams cp;
        cp.factors = static_cast<int>(chosen.size());
        const double alpha = ccdAlpha(cp);
        // Centre of each chosen factor in coding units; the others stay where
        // the best step put them.
        std::vector<double> centreCoding;
        for (int j : chosen)
            centreCoding.push_back(screenCoding[static_cast<std::size_t>(j)].toActual(pathCoded[static_cast<std::size_t>(best)][j]));
        ParameterSet fixed = params.base;
        for (const auto& [name, v] : pathPts[static_cast<std::size_t>(best)]) fixed.values[name] = v;
        json ccdRounds = json::array();
        int ccdPoints = 0;
        const int maxRounds = std::max(1, params.ccdRounds);
        for (int round = 1; round <= maxRounds; ++round) {
            std::vector<CalibrationFactor> rsmFactors;
            std::vector<FactorCoding> rsmCoding;
            for (std::size_t c = 0; c < chosen.size(); ++c) {
                const int j = chosen[c];
                const FactorCoding& screenC = screenCoding[static_cast<std::size_t>(j)];
                double half = params.ccdHalfRange * screenC.halfRange();
                const CalibrationFactor& f = params.factors[static_cast<std::size_t>(j)];
                if (!f.logScale && f.low > 0.0 && centreCoding[c] - alpha * half <= 0.0) half = 0.9 * centreCoding[c] / alpha;
                rsmCoding.push_back({f.name, centreCoding[c] - half, centreCoding[c] + half});
                CalibrationFactor g = f;
                g.low = parameterValue(f, centreCoding[c] - half);
                g.high = parameterValue(f, centreCoding[c] + half);
                rsmFactors.push_back(g);
            }
            SubFeedback fc(feedback, 0.5 + 0.4 * (round - 1) / maxRounds, 0.5 + 0.4 * round / maxRounds);
            CalibrationParams pr = params;
            RsmOutcome o = rsmStage(pool, fixed, rsmFactors, rsmCoding, params.targets, pr, stageBase + Ccd + 100 * (round - 1),
                                    stageText(params, "central composite design") +
                                        (round > 1 ? " (round " + std::to_string(round) + ")" : ""),
                                    fc);
            for (auto& run : o.stage.runs) run.point += ccdPoints;
            ccdPoints += static_cast<int>(o.stage.runs.size());
            const bool boundary = o.solutions.solutions.front().onBoundary;
            // On the sphere, but already within ccdDoneBelowPercent (inside the
            // lab's scatter): another design would buy nothing measurable.
            const bool closeEnough = boundary && o.predictedErrorPercent < params.ccdDoneBelowPercent;
            ccdRounds.push_back({{"round", round},
                                 {"centre", centreCoding},
                                 {"optimum_on_boundary", boundary},
                                 {"predicted_error_percent", o.predictedErrorPercent}});
            out.ccd.runs.insert(out.ccd.runs.end(), o.stage.runs.begin(), o.stage.runs.end());
            o.stage.runs.clear();
            out.ccd.analysis = o.stage.analysis;
            out.ccd.codedFactors = o.stage.codedFactors;
            out.ccdCoding = rsmCoding;
            out.ccdFactors = rsmFactors;
            out.solutions = std::move(o.solutions);
            out.optimum = std::move(o.optimum);
            if (!boundary) break;
            if (closeEnough) {
                ccdRounds.back()["not_designed_again"] = "the optimum lies on the design's sphere, but its predicted error is below " +
                                                         significantDigits(params.ccdDoneBelowPercent) + " %";
                break;
            }
            // Re-centre on the optimum (coding units) and design again.
            for (std::size_t c = 0; c < chosen.size(); ++c) centreCoding[c] = out.solutions.solutions.front().actual[c];
            if (round < maxRounds)
                out.warnings.push_back(stageText(params, "central composite design") + " round " + std::to_string(round) +
                                       ": the optimum lies on the design's sphere; designing again around it");
            else
                out.warnings.push_back(stageText(params, "central composite design") +
                                       ": the optimum still lies on the design's sphere after " +
                                       std::to_string(maxRounds) + " designs");
        }
        out.ccd.analysis["rounds"] = ccdRounds;
    }
    out.ccd.name = "ccd";
    feedback.throwIfCancelled();

    // 5. Confirmation run at the optimum.
    {
        SubFeedback fb(feedback, 0.9, 1.0);
        out.confirmation = runAt(pool, out.optimum, params.targets, params.preset, reps, params.seed,
                                 stageBase + Confirmation, fb, &out.confirmationRuns, /*allowMissing=*/true);
    }
    out.confirmation.name = "confirmation";
    for (std::size_t ti : testRepresentatives(params.targets)) out.confirmationTests.push_back(params.targets[ti].test);
    const auto conf = pointMeans(out.confirmation, 1, params.targets).front();
    out.confirmed = conf;
    for (const auto& t : params.targets) {
        const double v = conf.count(t.id()) ? conf.at(t.id()) : kNaN;
        out.confirmedErrorPercent[t.id()] = std::abs(t.measured - v) / std::abs(t.measured) * 100.0;
        if (!std::isfinite(v))
            out.warnings.push_back("the confirmation run at the optimum gives no " + t.id() +
                                   (out.confirmation.analysis.contains("runs_without_a_value")
                                        ? " (" + out.confirmation.analysis["runs_without_a_value"].front().value("why", std::string()) + ")"
                                        : std::string()));
    }
    out.confirmedCombinedErrorPercent = combinedErrorPercent(params.targets, conf);
    feedback.setProgress(1.0);
    return out;
}

json CalibrationResult::toJson() const {
    json j;
    j["screening"] = screening.analysis;
    j["steepest"] = steepest.analysis;
    j["ccd"] = ccd.analysis;
    j["significant_factors"] = significant;
    j["ccd_coding"] = ccdCoding;
    json factors = json::array();
    for (const auto& f : ccdFactors)
        factors.push_back({{"name", f.name}, {"low", f.low}, {"high", f.high}, {"log_scale", f.logScale}});
    j["ccd_factors"] = factors;
    j["solutions"] = solutions;
    j["optimum"] = optimumJson(optimum);
    j["confirmation"] = confirmationJson(confirmed, confirmedErrorPercent, confirmedCombinedErrorPercent);
    j["warnings"] = warnings;
    return j;
}

json optimumJson(const ParameterSet& optimum) {
    return {{"name", optimum.name}, {"values", optimum.values}, {"options", optimum.options}};
}

json confirmationJson(const std::map<std::string, double>& simulated,
                      const std::map<std::string, double>& relativeErrorPercent, double combinedErrorPercent) {
    return {{"simulated", simulated},
            {"relative_error_percent", relativeErrorPercent},
            {"combined_error_percent", combinedErrorPercent}};
}

}  // namespace petiolab::fitting
