#include "fitting/calibration/Calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/Error.h"
#include "fitting/doe/CentralComposite.h"
#include "fitting/doe/LenthAnalysis.h"
#include "fitting/doe/PlackettBurman.h"
#include "fitting/doe/RegressionAnova.h"
#include "fitting/doe/RegressionFit.h"

namespace petiolab::fitting {

namespace {

using nlohmann::json;

enum StageId { Screening = 1, Steepest = 2, Ccd = 3, Confirmation = 4, Strength = 7, StrengthConfirmation = 8 };  // 5, 6: validation

// The distinct virtual tests among the targets, in first-seen order; one run
// of a test serves every target feature of that test.
std::vector<std::size_t> testRepresentatives(const std::vector<CalibrationTarget>& targets) {
    std::vector<std::size_t> reps;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < targets.size(); ++i)
        if (seen.insert(targets[i].test).second) reps.push_back(i);
    return reps;
}

// The target's feature of a run. A missing one is an error naming what the
// run does report and why (its warnings, e.g. a curve the lab analysis could
// not read); with allowMissing (validation) it is NaN instead, so one
// unreadable held-out curve does not stop a finished calibration.
double featureOf(const SimulationResult& r, const CalibrationTarget& t, bool allowMissing) {
    const auto it = r.features.find(t.feature);
    if (it == r.features.end()) {
        if (allowMissing) return std::numeric_limits<double>::quiet_NaN();
        std::string known, why;
        for (const auto& [k, v] : r.features) known += (known.empty() ? "" : ", ") + k;
        for (const auto& w : r.warnings) why += "; " + w;
        throw Error("target " + t.id() + ": the simulator reports no feature '" + t.feature + "' (it has: " + known +
                    ")" + why);
    }
    return it->second;
}

// Runs `points` (full factor settings, SI) x replicates x tests and returns
// one StageRun per point and replicate.
CalibrationStage evaluate(RunPool& pool, const ParameterSet& base, const std::vector<CalibrationTarget>& targets,
                          const std::string& preset, int replicates, std::uint64_t seed, int stageId,
                          const std::vector<std::map<std::string, double>>& points,
                          const std::vector<std::vector<double>>& coded, Feedback& feedback,
                          std::vector<SimulationResult>* firstReplicate = nullptr, bool allowMissing = false) {
    const auto reps = testRepresentatives(targets);
    std::vector<SimulationRequest> requests;
    for (std::size_t p = 0; p < points.size(); ++p)
        for (int r = 0; r < replicates; ++r)
            for (std::size_t ti : reps) {
                SimulationRequest q = targets[ti].request;
                q.parameters = base;
                for (const auto& [name, v] : points[p]) q.parameters.values[name] = v;
                q.seed = runSeed(seed, stageId, static_cast<int>(p) + 1, r);
                q.preset = preset;
                requests.push_back(std::move(q));
            }
    const auto results = pool.run(requests, feedback);
    CalibrationStage stage;
    std::size_t k = 0;
    for (std::size_t p = 0; p < points.size(); ++p)
        for (int r = 0; r < replicates; ++r) {
            StageRun run;
            run.point = static_cast<int>(p) + 1;
            run.replicate = r;
            run.seed = runSeed(seed, stageId, run.point, r);
            run.coded = coded.empty() ? std::vector<double>{} : coded[p];
            run.actual = points[p];
            for (std::size_t ti : reps) {
                const SimulationResult& res = results[k++];
                if (firstReplicate && r == 0) firstReplicate->push_back(res);
                for (const auto& t : targets)
                    if (t.test == targets[ti].test) run.values[t.id()] = featureOf(res, t, allowMissing);
            }
            run.errorPercent = combinedErrorPercent(targets, run.values);
            stage.runs.push_back(std::move(run));
        }
    return stage;
}

// Mean of each target value and of the error over the replicates of each point.
std::vector<std::map<std::string, double>> pointMeans(const CalibrationStage& s, int points) {
    std::vector<std::map<std::string, double>> m(points);
    std::vector<int> n(points, 0);
    for (const auto& r : s.runs) {
        for (const auto& [id, v] : r.values) m[r.point - 1][id] += v;
        ++n[r.point - 1];
    }
    for (int p = 0; p < points; ++p)
        for (auto& [id, v] : m[p]) v /= std::max(1, n[p]);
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

DesignPoints designPoints(const Design& design, const std::vector<std::string>& names) {
    DesignPoints d;
    const Eigen::MatrixXd act = design.actual();
    for (int i = 0; i < design.runs(); ++i) {
        std::map<std::string, double> p;
        std::vector<double> c;
        for (int j = 0; j < static_cast<int>(names.size()); ++j) {  // the factors set by setFactors(names, ...)
            p[names[static_cast<std::size_t>(j)]] = act(i, j);
            c.push_back(design.coded(i, j));
        }
        d.points.push_back(std::move(p));
        d.coded.push_back(std::move(c));
    }
    return d;
}

Eigen::MatrixXd codedMatrix(const CalibrationStage& s) {
    Eigen::MatrixXd X(static_cast<int>(s.runs.size()), static_cast<int>(s.runs.front().coded.size()));
    for (int i = 0; i < X.rows(); ++i)
        for (int j = 0; j < X.cols(); ++j) X(i, j) = s.runs[i].coded[j];
    return X;
}

Eigen::VectorXd responseOf(const CalibrationStage& s, const std::string& id) {
    Eigen::VectorXd y(static_cast<int>(s.runs.size()));
    for (int i = 0; i < y.size(); ++i) y(i) = s.runs[i].values.at(id);
    return y;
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
    std::vector<FactorCoding> coding;
    OptimiserResult solutions;
    ParameterSet optimum;
};

// A rotatable central composite design over `factors` (every other parameter
// from `fixed`), a quadratic surface per target with its ANOVA, and the
// optimum toward the target(s) inside the design's sphere: the target value
// itself for one target, the Derringer-Suich desirability of all of them for
// several.
RsmOutcome rsmStage(RunPool& pool, const ParameterSet& fixed, const std::vector<FactorCoding>& factors,
                    const std::vector<CalibrationTarget>& targets, const CalibrationParams& params, int stageId,
                    const std::string& label, Feedback& feedback) {
    RsmOutcome out;
    const int reps = std::max(1, params.replicates);
    CentralCompositeParams cp;
    cp.factors = static_cast<int>(factors.size());
    cp.centerPoints = params.ccdCenterPoints;
    const double alpha = ccdAlpha(cp);
    std::vector<std::string> names;
    std::vector<double> low, high;
    for (const auto& f : factors) {
        names.push_back(f.name);
        low.push_back(f.low);
        high.push_back(f.high);
    }
    out.coding = factors;
    Design ccd = centralComposite(cp);
    ccd.setFactors(names, low, high);
    {
        const DesignPoints d = designPoints(ccd, names);
        feedback.message(label + ": " + std::to_string(ccd.runs()) + " runs x " + std::to_string(reps) +
                         " replicate(s)");
        out.stage = evaluate(pool, fixed, targets, params.preset, reps, params.seed, stageId, d.points, d.coded, feedback);
    }
    out.stage.codedFactors = names;
    out.stage.analysis["design"] = ccd;
    const Eigen::MatrixXd Xc = codedMatrix(out.stage);
    std::vector<RegressionFit> quadratic;
    for (const auto& t : targets) {
        quadratic.push_back(RegressionFit::fit(ModelSpec::quadratic(names), Xc, responseOf(out.stage, t.id())));
        out.stage.analysis["targets"][t.id()] = fitJson(quadratic.back());
    }

    OptimiserParams op;
    op.goal = OptimiseGoal::Target;
    op.region = RegionShape::Sphere;
    op.radius = alpha;
    op.coding = out.coding;
    op.seed = params.seed;
    NullFeedback quiet;
    if (targets.size() == 1) {
        op.target = targets.front().measured;
        out.solutions = ResponseOptimiser::optimise(quadratic.front(), op, quiet);
    } else {
        std::vector<const RegressionFit*> fits;
        std::vector<DesirabilitySpec> specs;
        for (std::size_t i = 0; i < targets.size(); ++i) {
            const auto& t = targets[i];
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
        out.optimum.values[factors[j].name] = top.actual[j];
    return out;
}

}  // namespace

double combinedErrorPercent(const std::vector<CalibrationTarget>& targets,
                            const std::map<std::string, double>& simulated) {
    double sum = 0.0, wsum = 0.0;
    for (const auto& t : targets) {
        const auto it = simulated.find(t.id());
        if (it == simulated.end()) continue;
        const double rf = std::abs(t.measured - it->second) / std::abs(t.measured) * 100.0;
        sum += t.weight * rf * rf;
        wsum += t.weight;
    }
    return wsum > 0.0 ? std::sqrt(sum / wsum) : std::numeric_limits<double>::quiet_NaN();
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

CalibrationResult calibrate(RunPool& pool, const CalibrationParams& params, Feedback& feedback) {
    if (params.targets.empty()) throw Error("calibration: no targets");
    if (params.factors.size() < 2) throw Error("calibration: needs at least two factors");
    for (const auto& t : params.targets)
        if (!(std::abs(t.measured) > 0.0) || !std::isfinite(t.measured))
            throw Error("target " + t.id() + ": the measured value must be finite and non-zero");
    const int k = static_cast<int>(params.factors.size());
    const int reps = std::max(1, params.replicates);
    CalibrationResult out;
    std::vector<std::string> names;
    std::vector<double> lows, highs;
    for (const auto& f : params.factors) {
        names.push_back(f.name);
        lows.push_back(f.low);
        highs.push_back(f.high);
    }

    // 1. Plackett-Burman screening.
    Design pb = plackettBurman({params.screeningRuns, k, 0, false});
    pb.setFactors(names, lows, highs);
    {
        const DesignPoints d = designPoints(pb, names);
        SubFeedback fb(feedback, 0.0, 0.3);
        feedback.message("screening: Plackett-Burman, " + std::to_string(pb.runs()) + " runs x " +
                         std::to_string(reps) + " replicate(s)");
        out.screening = evaluate(pool, params.base, params.targets, params.preset, reps, params.seed, Screening,
                                 d.points, d.coded, fb);
    }
    out.screening.name = "screening";
    if (reps > 1 && replicatesIdentical(out.screening))
        out.warnings.push_back("the replicates gave identical results (the simulator ignores the seed, e.g. a lattice "
                               "packing), so they supply no pure error; use a random packing for replicates");
    out.screening.codedFactors = names;
    out.screening.analysis["design"] = pb;

    const Eigen::MatrixXd Xs = codedMatrix(out.screening);
    std::vector<double> score(k, 0.0);
    std::vector<bool> isSignificant(k, false);
    std::map<std::string, RegressionFit> linear;
    for (const auto& t : params.targets) {
        const RegressionFit fit = RegressionFit::fit(ModelSpec::linear(names), Xs, responseOf(out.screening, t.id()));
        json tj = fitJson(fit);
        // Lenth needs one value per run of the two-level design.
        try {
            const auto means = pointMeans(out.screening, pb.runs());
            Eigen::VectorXd ym(pb.runs());
            for (int i = 0; i < pb.runs(); ++i) ym(i) = means[i].at(t.id());
            const RegressionFit mfit = RegressionFit::fit(ModelSpec::linear(names), pb.coded, ym);
            const LenthAnalysis lenth = LenthAnalysis::ofFit(mfit, {params.alpha});
            tj["lenth"] = lenth;
            for (int j = 0; j < k; ++j)
                if (lenth.effects[j].exceedsME) isSignificant[j] = true;
        } catch (const Error& e) {
            tj["lenth_error"] = e.message();
        }
        for (int j = 0; j < k; ++j) {
            const CoefficientRow& row = fit.coefficients()[j + 1];
            if (std::isfinite(row.p) && row.p < params.alpha) isSignificant[j] = true;
            const double s = std::isfinite(row.t) ? std::abs(row.t) : std::abs(row.coef);
            score[j] = std::max(score[j], s);
        }
        out.screening.analysis["targets"][t.id()] = tj;
        linear.emplace(t.id(), fit);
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
        out.warnings.push_back("screening found fewer than two significant factors; the CCD uses the two largest effects");
        for (int j : order)
            if (chosen.size() < 2 && std::find(chosen.begin(), chosen.end(), j) == chosen.end()) chosen.push_back(j);
    }
    for (int j : chosen) out.significant.push_back(names[j]);
    out.screening.analysis["significant"] = out.significant;
    feedback.throwIfCancelled();

    // 2. Steepest path on the combined relative error: the gradient of
    // sum w ((y_i - T_i)/T_i)^2 through the first-order models, at the centre.
    std::vector<double> grad(k, 0.0);
    for (const auto& t : params.targets) {
        const RegressionFit& fit = linear.at(t.id());
        const double y0 = fit.beta()(0);
        for (int j : chosen)
            grad[j] += 2.0 * t.weight * (y0 - t.measured) / (t.measured * t.measured) * fit.beta()(j + 1);
    }
    double gmax = 0.0;
    for (double g : grad) gmax = std::max(gmax, std::abs(g));
    if (!(gmax > 0.0)) throw Error("calibration: the screening models give no direction that reduces the error");
    std::vector<double> step(k, 0.0);
    for (int j : chosen) step[j] = -grad[j] / gmax * params.steepestStep;
    std::vector<std::map<std::string, double>> pathPts;
    std::vector<std::vector<double>> pathCoded;
    for (int s = 0; s <= params.steepestSteps; ++s) {
        std::map<std::string, double> p = midValues(params.factors);
        std::vector<double> c(k, 0.0);
        bool valid = true;
        for (int j = 0; j < k; ++j) {
            c[j] = s * step[j];
            const FactorCoding fc{names[j], lows[j], highs[j]};
            p[names[j]] = fc.toActual(c[j]);
            if (lows[j] > 0.0 && !(p[names[j]] > 0.0)) valid = false;  // a stiffness cannot go negative
        }
        if (!valid) break;
        pathPts.push_back(p);
        pathCoded.push_back(c);
    }
    {
        SubFeedback fb(feedback, 0.3, 0.5);
        feedback.message("steepest path: " + std::to_string(pathPts.size()) + " steps");
        out.steepest = evaluate(pool, params.base, params.targets, params.preset, reps, params.seed, Steepest, pathPts,
                                pathCoded, fb);
    }
    out.steepest.name = "steepest";
    out.steepest.codedFactors = names;
    const auto pathMeans = pointMeans(out.steepest, static_cast<int>(pathPts.size()));
    int best = 0;
    double bestErr = std::numeric_limits<double>::infinity();
    json steps = json::array();
    for (std::size_t s = 0; s < pathPts.size(); ++s) {
        const double e = combinedErrorPercent(params.targets, pathMeans[s]);
        steps.push_back({{"step", s}, {"coded", pathCoded[s]}, {"actual", pathPts[s]}, {"mean", pathMeans[s]},
                         {"error_percent", e}});
        if (e < bestErr) {
            bestErr = e;
            best = static_cast<int>(s);
        }
    }
    out.steepest.analysis = {{"gradient_coded", grad}, {"step_coded", step}, {"steps", steps}, {"best_step", best},
                             {"best_error_percent", bestErr}};
    if (best == static_cast<int>(pathPts.size()) - 1 && best > 0)
        out.warnings.push_back("the error still fell at the last step of the steepest path; the optimum may lie beyond");
    feedback.throwIfCancelled();

    // 3. Rotatable CCD around the best step, 4. quadratic surfaces and the
    // optimum toward the target(s).
    {
        CentralCompositeParams cp;
        cp.factors = static_cast<int>(chosen.size());
        const double alpha = ccdAlpha(cp);
        std::vector<FactorCoding> rsm;
        for (int j : chosen) {
            const FactorCoding screen{names[j], lows[j], highs[j]};
            const double centre = screen.toActual(pathCoded[best][j]);
            double half = params.ccdHalfRange * screen.halfRange();
            if (lows[j] > 0.0 && centre - alpha * half <= 0.0) half = 0.9 * centre / alpha;
            rsm.push_back({names[j], centre - half, centre + half});
        }
        ParameterSet fixed = params.base;
        for (const auto& [name, v] : midValues(params.factors)) fixed.values[name] = v;
        SubFeedback fb(feedback, 0.5, 0.85);
        RsmOutcome o = rsmStage(pool, fixed, rsm, params.targets, params, Ccd, "central composite design", fb);
        out.ccd = std::move(o.stage);
        out.ccdCoding = std::move(o.coding);
        out.solutions = std::move(o.solutions);
        out.optimum = std::move(o.optimum);
    }
    out.ccd.name = "ccd";
    feedback.throwIfCancelled();

    // 5. Confirmation run at the optimum.
    bool noBondBroke = false;
    double stressNormal = 0.0, stressShear = 0.0;
    std::vector<SimulationResult> first;
    {
        SubFeedback fb(feedback, 0.85, params.fitStrengths && !params.strengthTargets.empty() ? 0.88 : 1.0);
        out.confirmation =
            runAt(pool, out.optimum, params.targets, params.preset, reps, params.seed, Confirmation, fb, &first);
        for (const auto& r : first) {
            const auto it = r.features.find("broken_bond_fraction");
            if (it != r.features.end() && it->second == 0.0) noBondBroke = true;
            auto diag = [&](const char* key) {
                const auto d = r.diagnostics.find(key);
                return d == r.diagnostics.end() ? 0.0 : d->second;
            };
            stressNormal = std::max(stressNormal, diag("bond_normal_stress_max_Pa"));
            stressShear = std::max(stressShear, diag("bond_shear_stress_max_Pa"));
        }
    }
    out.confirmation.name = "confirmation";
    out.confirmationRuns = first;
    std::vector<CalibrationTarget> finalTargets = params.targets;
    const CalibrationStage* finalConfirmation = &out.confirmation;

    // 6. Strengths, when the stiffness optimum breaks no bond.
    if (noBondBroke && params.fitStrengths && !params.strengthTargets.empty() && stressNormal > 0 && stressShear > 0) {
        feedback.throwIfCancelled();
        const std::string sn = "bond_normal_stiffness_N_per_m3";
        const auto snIt = out.optimum.values.find(sn);
        std::vector<FactorCoding> rsm;
        CentralCompositeParams cp;
        cp.factors = snIt != out.optimum.values.end() && snIt->second > 0 ? 3 : 2;
        const double alpha = ccdAlpha(cp);
        // The design's axial points reach alpha x the half-range: code the
        // requested [low, high] span as the axial span, so every run stays inside it.
        auto axialCoding = [&](const std::string& key, double lo, double hi) {
            const double c = 0.5 * (lo + hi), h = 0.5 * (hi - lo) / alpha;
            return FactorCoding{key, c - h, c + h};
        };
        if (cp.factors == 3)
            rsm.push_back(axialCoding(sn, params.strengthStiffnessLow * snIt->second,
                                      params.strengthStiffnessHigh * snIt->second));
        rsm.push_back(axialCoding("bond_normal_strength_Pa", params.strengthLowFraction * stressNormal,
                                  params.strengthHighFraction * stressNormal));
        rsm.push_back(axialCoding("bond_shear_strength_Pa", params.strengthLowFraction * stressShear,
                                  params.strengthHighFraction * stressShear));
        for (const auto& t : params.strengthTargets) {
            const bool dup = std::any_of(finalTargets.begin(), finalTargets.end(),
                                         [&](const CalibrationTarget& u) { return u.id() == t.id(); });
            if (!dup) finalTargets.push_back(t);
        }
        for (auto& t : finalTargets)
            if (t.request.protocol.endDisplacement > 0) t.request.protocol.endDisplacement *= params.strengthExtentFactor;
        SubFeedback fb(feedback, 0.88, 0.98);
        RsmOutcome o = rsmStage(pool, out.optimum, rsm, finalTargets, params, Strength, "strength design", fb);
        out.strength = std::move(o.stage);
        out.strength.name = "strength";
        out.strength.analysis["largest_bond_stress_at_confirmation_Pa"] = {{"normal", stressNormal},
                                                                            {"shear", stressShear}};
        out.strengthCoding = std::move(o.coding);
        out.strengthSolutions = std::move(o.solutions);
        out.optimum = std::move(o.optimum);
        out.strengthsFitted = true;
        feedback.throwIfCancelled();
        SubFeedback fc(feedback, 0.98, 1.0);
        first.clear();
        out.strengthConfirmation =
            runAt(pool, out.optimum, finalTargets, params.preset, reps, params.seed, StrengthConfirmation, fc, &first);
        out.strengthConfirmation.name = "strength-confirmation";
        out.confirmationRuns = first;
        finalConfirmation = &out.strengthConfirmation;
        for (const auto& r : first) {
            const auto it = r.features.find("broken_bond_fraction");
            if (it != r.features.end() && it->second == 0.0) {
                out.warnings.push_back("no bond broke even after the strength stage: widen the strength range");
                break;
            }
        }
    } else if (noBondBroke) {
        out.warnings.push_back(
            "no bond broke in the confirmation run: the bond strengths are not identified by these targets "
            "(DESIGN.md); add a post-peak or strength feature, or lower the strength ranges");
    }
    for (std::size_t ti : testRepresentatives(finalTargets)) out.confirmationTests.push_back(finalTargets[ti].test);
    const auto conf = pointMeans(*finalConfirmation, 1).front();
    out.confirmed = conf;
    for (const auto& t : finalTargets)
        out.confirmedErrorPercent[t.id()] = std::abs(t.measured - conf.at(t.id())) / std::abs(t.measured) * 100.0;
    out.confirmedCombinedErrorPercent = combinedErrorPercent(finalTargets, conf);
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
    j["solutions"] = solutions;
    j["optimum"] = {{"name", optimum.name}, {"values", optimum.values}, {"options", optimum.options}};
    if (strengthsFitted) {
        j["strength"] = strength.analysis;
        j["strength_coding"] = strengthCoding;
        j["strength_solutions"] = strengthSolutions;
    }
    j["strengths_fitted"] = strengthsFitted;
    j["confirmation"] = {{"simulated", confirmed},
                         {"relative_error_percent", confirmedErrorPercent},
                         {"combined_error_percent", confirmedCombinedErrorPercent}};
    j["warnings"] = warnings;
    return j;
}

}  // namespace petiolab::fitting
