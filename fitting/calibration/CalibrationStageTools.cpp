#include "fitting/calibration/CalibrationStageTools.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/Error.h"
#include "fitting/doe/CentralComposite.h"
#include "fitting/doe/PlackettBurman.h"
#include "fitting/doe/RegressionAnova.h"
#include "fitting/doe/TwoLevelFactorial.h"

namespace petiolab::fitting::stagetools {

using nlohmann::json;

namespace {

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

bool complete(const StageRun& r) {
    for (const auto& [id, v] : r.values)
        if (!std::isfinite(v)) return false;
    return true;
}

}  // namespace

std::vector<std::size_t> testRepresentatives(const std::vector<CalibrationTarget>& targets) {
    std::vector<std::size_t> reps;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < targets.size(); ++i)
        if (seen.insert(targets[i].test).second) reps.push_back(i);
    return reps;
}

CalibrationStage evaluate(RunPool& pool, const ParameterSet& base, const std::vector<CalibrationTarget>& targets,
                          const std::string& preset, int replicates, std::uint64_t seed, int stageId,
                          const std::vector<std::map<std::string, double>>& points,
                          const std::vector<std::vector<double>>& coded, Feedback& feedback,
                          std::vector<SimulationResult>* firstReplicate, bool allowMissing,
                          int firstPoint, bool oneSeed) {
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

void requireRuns(const std::vector<std::size_t>& rows, int terms, const CalibrationStage& s, const std::string& what) {
    if (static_cast<int>(rows.size()) >= terms) return;
    std::string why;
    if (s.analysis.contains("runs_without_a_value") && !s.analysis["runs_without_a_value"].empty())
        why = ": " + s.analysis["runs_without_a_value"].front().value("why", std::string());
    throw Error("calibration, " + what + ": " + std::to_string(rows.size()) + " of " + std::to_string(s.runs.size()) +
                " runs gave every target, " + std::to_string(terms) + " are needed for the model" + why);
}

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

}  // namespace petiolab::fitting::stagetools
