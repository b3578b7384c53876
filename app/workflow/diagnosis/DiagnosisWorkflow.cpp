#include "app/workflow/diagnosis/DiagnosisWorkflow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonText.h"
#include "core/SignificantDigits.h"
#include "fitting/calibration/Calibration.h"
#include "fitting/calibration/LabFeaturePool.h"

namespace petiolab::app {

namespace {

// Seeds of the screening's runs: a stage of their own.
constexpr int kScreeningStage = 7;

std::string summaryOf(const DiagnosisResult& r) {
    std::ostringstream o;
    o << r.gapMap.summary;
    const auto& s = r.screening;
    if (!r.modelFormCells.empty()) {
        o << r.modelFormCells.size() << " cell(s) missed by more than the model-form limit, left out of the screening, "
          << "the refits and the shrink (the model's own curve shape):\n";
        for (const auto& c : r.modelFormCells) o << "  " << c << "\n";
    }
    o << "effects screened on " << r.screenedCells << " testable cell(s) after refitting " << s.baseParameters
      << " base direction(s) (local sensitivities; the shrink below refits):\n";
    for (const auto& e : s.ranking) {
        o << "  " << e.effect << ": ";
        if (!e.testable) {
            o << e.note << "\n";
            continue;
        }
        o << "explains " << significantDigits(100.0 * e.explainedShare) << " % of the gap (chi2 "
          << significantDigits(e.deltaChiSquare) << ", p adjusted " << significantDigits(e.pAdjusted) << "), magnitude "
          << significantDigits(e.magnitude) << " +- " << significantDigits(e.magnitudeSe) << " x typical"
          << (e.beatsScatter ? ", beats the scatter" : "") << (e.note.empty() ? "" : "; " + e.note) << "\n";
    }
    for (const auto& p : s.notSeparable)
        o << "  not separable with these tests: " << p.a << " and " << p.b << " (cosine "
          << significantDigits(p.cosine) << ")\n";
    o << "screening's verdict: " << s.verdict << "\n";
    if (!r.refits.empty()) {
        o << "refitted for real, by held-out shrink (the verdict must beat the scatter and shrink the held-out gap):\n";
        for (const auto& x : r.refits)
            o << "  " << (x.effect.empty() ? std::string("(none)") : x.effect) << ": "
              << (x.measured() ? significantDigits(100.0 * x.measure.shrink) + " % (" + significantDigits(100.0 * x.measure.low) +
                                     " to " + significantDigits(100.0 * x.measure.high) + " %)"
                               : x.note)
              << (x.comparedWithControl ? "; beyond the control " + significantDigits(100.0 * x.beyondControl.gain) + " % (" +
                                              significantDigits(100.0 * x.beyondControl.low) + " to " +
                                              significantDigits(100.0 * x.beyondControl.high) + " %)"
                                        : std::string())
              << "\n";
    }
    if (r.baseOnly.measured())
        o << "  control, the base parameters refitted alone: " << significantDigits(100.0 * r.baseOnly.measure.shrink)
          << " % (" << significantDigits(100.0 * r.baseOnly.measure.low) << " to "
          << significantDigits(100.0 * r.baseOnly.measure.high) << " %); an effect must shrink the held-out gap beyond it (paired: the share of the gap it leaves that the effect closes, its interval above 0)\n";
    o << "verdict: " << r.verdict << "\n";
    o << r.shrink.summary();
    if (r.pairShrink.measured()) o << "together with the effect it cannot be told from:\n" << r.pairShrink.summary();
    return o.str();
}

}  // namespace

DiagnosisResult runDiagnosis(const Study& study, Simulator& simulator, const fitting::SimulatorFactory& factory,
                             const DiagnosisOptions& options, Feedback& feedback) {
    const auto start = std::chrono::steady_clock::now();
    if (!(options.baseStep > 1.0)) throw Error("diagnosis: the base step must be a factor above 1");
    const std::vector<ParameterSpec> specs = simulator.parameterSpecs();
    DiagnosisResult r;
    const std::vector<std::string> declared = effectNames(specs);
    r.effects = options.effects.empty() ? declared : options.effects;
    for (const auto& e : r.effects)
        if (std::find(declared.begin(), declared.end(), e) == declared.end())
            throw Error("--effects: '" + e + "' is not an effect of the model (it has " +
                        [&] {
                            std::string all;
                            for (const auto& d : declared) all += (all.empty() ? "" : ", ") + d;
                            return all.empty() ? std::string("none") : all;
                        }() +
                        ")");
    const ParameterSet& calibrated = options.gapMap.parameters;
    for (const char* role : {ParameterRole::BondNormalStiffness, ParameterRole::BondShearStiffness,
                             ParameterRole::BondNormalStrength, ParameterRole::BondShearStrength})
        for (const auto& p : specs)
            if (p.role == role && calibrated.values.count(p.name) && calibrated.get(p.name) != 0.0)
                r.baseParameters.push_back(p.name);

    {
        SubFeedback fb(feedback, 0.0, 0.4);
        r.gapMap = runGapMap(study, simulator, factory, options.gapMap, fb);
    }
    feedback.throwIfCancelled();

    // The points: the calibrated values, each base parameter up, each effect on.
    std::vector<std::map<std::string, double>> points(1);
    for (const auto& name : r.baseParameters) points.push_back({{name, calibrated.get(name) * options.baseStep}});
    for (const auto& effect : r.effects) {
        std::map<std::string, double> on;
        for (const auto& p : specs)
            if (p.effect == effect) on[p.name] = p.typical;
        points.push_back(on);
    }
    fitting::RunPoolOptions po;
    po.jobs = options.gapMap.jobs;
    po.cacheFolder = study.folder / "diagnosis" / "cache";
    fitting::LabFeaturePool analysed(simulator, factory, po);
    fitting::RunPool& pool = analysed.pool();
    feedback.message("effect screening: " + std::to_string(points.size()) + " point(s) x " +
                     std::to_string(r.gapMap.groups.size()) + " group(s)");
    fitting::CalibrationStage stage;
    {
        SubFeedback fb(feedback, 0.4, 0.8);
        stage = fitting::evaluateAtOneSeed(pool, calibrated, r.gapMap.inputs.targets, options.gapMap.preset,
                                           options.gapMap.seed, kScreeningStage, points, fb);
    }
    feedback.throwIfCancelled();
    r.runs = pool.stats();

    const double fdr = options.gapMap.falseDiscoveryRate;
    std::vector<std::map<std::string, double>> at;
    for (const auto& run : stage.runs) at.push_back(modelCellsAt(r.gapMap.inputs, run, fdr));
    // The testable cells every point gave a value for.
    std::vector<const fitting::GapCell*> cells;
    for (const auto& c : r.gapMap.map.cells) {
        if (!std::isfinite(c.p) || !(c.standardError > 0)) continue;
        if (std::abs(c.gap / c.standardError) > options.modelFormLimit) {
            r.modelFormCells.push_back(c.group.label() + " " + c.feature + (c.contrast.empty() ? "" : " [" + c.contrast + "]") +
                                       ": " + significantDigits(c.gap / c.standardError) + " standard errors");
            continue;
        }
        bool everywhere = true;
        for (const auto& m : at) {
            const auto it = m.find(cellKey(c));
            everywhere = everywhere && it != m.end() && std::isfinite(it->second);
        }
        if (everywhere) cells.push_back(&c);
    }
    r.screenedCells = static_cast<int>(cells.size());
    const int n = r.screenedCells, nb = static_cast<int>(r.baseParameters.size());
    Eigen::VectorXd z(n);
    Eigen::MatrixXd base(n, nb);
    std::vector<fitting::EffectColumn> columns;
    for (const auto& e : r.effects) {
        // How far its plausible range reaches, in typicals, over the
        // parameters that set its magnitude (typical away from null).
        double reach = std::numeric_limits<double>::infinity();
        for (const auto& p : specs)
            if (p.effect == e && p.typical != p.nullValue) {
                const double end = p.typical > p.nullValue ? p.high : p.low;
                reach = std::min(reach, (end - p.nullValue) / (p.typical - p.nullValue));
            }
        columns.push_back({e, Eigen::VectorXd(n), reach});
    }
    const double logStep = std::log(options.baseStep);
    for (int i = 0; i < n; ++i) {
        const fitting::GapCell& c = *cells[i];
        const std::string key = cellKey(c);
        const double at0 = at[0].at(key);
        z(i) = c.gap / c.standardError;
        for (int k = 0; k < nb; ++k) base(i, k) = (at[1 + k].at(key) - at0) / logStep / c.standardError;
        for (std::size_t e = 0; e < columns.size(); ++e)
            columns[e].change(i) = (at[1 + nb + e].at(key) - at0) / c.standardError;
    }
    fitting::EffectScreeningOptions so;
    so.alpha = options.alpha;
    r.screening = fitting::screenEffects(z, base, columns, so);
    for (const auto& score : r.screening.ranking) {
        if (!score.testable || !(score.magnitude > 0)) continue;
        for (const auto& p : specs)
            if (p.effect == score.effect) r.fittedParams[score.effect][p.name] = p.nullValue + score.magnitude * (p.typical - p.nullValue);
    }

    // The top candidates refitted for real, each measured on held-out tests:
    // the screening's verdict first, then the best-ranked testable effects
    // that would move the model towards the lab.
    std::vector<const fitting::EffectScore*> candidates;
    for (const auto& score : r.screening.ranking)
        if (score.effect == r.screening.verdict) candidates.push_back(&score);
    for (const auto& score : r.screening.ranking)
        if (static_cast<int>(candidates.size()) < std::max(1, options.refitCandidates) && score.testable &&
            score.magnitude > 0 && score.effect != r.screening.verdict)
            candidates.push_back(&score);
    ScreenedCells screened{cells, z, base, at[0], r.baseParameters};
    ShrinkRunOptions ro;
    ro.preset = options.gapMap.preset;
    ro.seed = options.gapMap.seed;
    ro.stage = kScreeningStage;
    ro.falseDiscoveryRate = fdr;
    ro.bootstrapReplicates = options.bootstrapReplicates;
    ro.huberCap = so.huberCap;
    ro.refitSteps = options.refitSteps;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        ShrinkEffect effect;
        for (const auto& c : columns)
            if (c.effect == candidates[k]->effect) effect = {c.effect, {c.effect}, Eigen::MatrixXd(c.change), {c.maxMagnitude}, false};
        const double span = 0.1 / static_cast<double>(candidates.size());
        SubFeedback fb(feedback, 0.8 + span * static_cast<double>(k), 0.8 + span * static_cast<double>(k + 1));
        r.refits.push_back(measureHeldOutShrink(r.gapMap, screened, effect, specs, calibrated, pool, ro, fb));
        feedback.throwIfCancelled();
    }
    if (!r.refits.empty()) {
        // The control: the base parameters refitted the same way, no effect.
        ShrinkEffect none;
        none.name = "no effect (the base parameters refitted alone)";
        none.change = Eigen::MatrixXd(static_cast<Eigen::Index>(cells.size()), 0);
        SubFeedback fb(feedback, 0.9, 0.95);
        r.baseOnly = measureHeldOutShrink(r.gapMap, screened, none, specs, calibrated, pool, ro, fb);
        feedback.throwIfCancelled();
    }
    r.runs = pool.stats();
    r.verdict = rankRefitsAndChooseVerdict(r.refits, r.screening, &r.baseOnly);
    for (auto& x : r.refits) x.isVerdict = !x.effect.empty() && x.effect == r.verdict;
    if (!r.refits.empty()) {
        r.shrink = r.refits.front();
        for (const auto& x : r.refits)
            if (x.isVerdict) r.shrink = x;
    } else {
        r.shrink.note = "no testable effect would move the model towards the lab: nothing to add";
    }
    // The verdict and an effect the tests cannot tell it from, refitted
    // together: how far the two close the held-out gap beside the one alone.
    for (const auto& pair : r.screening.notSeparable) {
        if (r.verdict == "none" || (pair.a != r.verdict && pair.b != r.verdict)) continue;
        const std::string partner = pair.a == r.verdict ? pair.b : pair.a;
        const fitting::EffectColumn *first = nullptr, *second = nullptr;
        for (const auto& c : columns) {
            if (c.effect == r.verdict) first = &c;
            if (c.effect == partner) second = &c;
        }
        if (!first || !second) continue;
        ShrinkEffect both;
        both.name = r.verdict + " + " + partner;
        both.effects = {r.verdict, partner};
        both.change = Eigen::MatrixXd(first->change.size(), 2);
        both.change << first->change, second->change;
        both.reach = {first->maxMagnitude, second->maxMagnitude};
        SubFeedback fb(feedback, 0.95, 1.0);
        r.pairShrink = measureHeldOutShrink(r.gapMap, screened, both, specs, calibrated, pool, ro, fb);
        r.runs = pool.stats();
        break;
    }
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.summary = summaryOf(r);
    return r;
}

std::vector<std::string> DiagnosisResult::rankedEffects() const {
    std::vector<std::string> order;
    for (const auto& x : refits)
        if (x.measured()) order.push_back(x.effect);
    for (const auto& e : screening.ranking)
        if (std::find(order.begin(), order.end(), e.effect) == order.end()) order.push_back(e.effect);
    return order;
}

nlohmann::json DiagnosisResult::toJson() const {
    const nlohmann::json s = screening.toJson();
    nlohmann::json notTestable = nlohmann::json::array();
    for (const auto& n : gapMap.notTestable) notTestable.push_back({{"effect", n.effect}, {"why", n.why}});
    for (const auto& e : screening.ranking)
        if (!e.testable) notTestable.push_back({{"effect", e.effect}, {"why", e.note}});
    // The refitted candidates first, in held-out order, then the rest in the
    // screening's order.
    nlohmann::json ranking = nlohmann::json::array();
    auto entry = [&](const std::string& effect) {
        for (auto e : s.at("ranking"))
            if (e.at("effect") == effect) {
                const auto it = fittedParams.find(effect);
                e["params"] = it == fittedParams.end() ? nlohmann::json::object() : nlohmann::json(it->second);
                e["refitted"] = false;
                for (const auto& x : refits)
                    if (x.effect == effect && x.measured()) {
                        e["refitted"] = true;
                        e["held_out_shrink"] = x.measure.shrink;
                        e["held_out_interval"] = {x.measure.low, x.measure.high};
                        if (x.comparedWithControl) {
                            e["beyond_control"] = x.beyondControl.gain;
                            e["beyond_control_interval"] = {x.beyondControl.low, x.beyondControl.high};
                        }
                        e["params"] = x.refittedModel.parameters;
                    }
                return e;
            }
        return nlohmann::json();
    };
    for (const auto& effect : rankedEffects()) ranking.push_back(entry(effect));
    return {{"verdict", verdict},
            {"screening_verdict", s.at("verdict")},
            {"ranking", ranking},
            {"ranking_method", "the top candidates of a screening (local sensitivities at one seed, the base "
                               "parameters' directions projected out) refitted with the base parameters and ranked by "
                               "their shrink of the gap on held-out tests; the verdict beats the scatter in the "
                               "screening and shrinks the held-out gap (interval above 0) beyond the base parameters "
                               "refitted alone (shrink_control): it closes part of the gap they leave, a paired "
                               "bootstrap interval above 0 (beyond_control)"},
            {"gap_map", gapMap.map.toJson()},
            {"not_separable", s.at("not_separable")},
            {"not_testable", notTestable},
            {"shrink", shrink.rowsJson()},
            {"shrink_summary", shrink.summaryJson()},
            {"held_out_curves", shrink.curvesJson()},
            {"shrink_control", baseOnly.measured() ? baseOnly.summaryJson() : nlohmann::json(nullptr)},
            {"shrink_pair", pairShrink.measured() ? nlohmann::json{{"summary", pairShrink.summaryJson()},
                                                                   {"rows", pairShrink.rowsJson()}}
                                                  : nlohmann::json(nullptr)},
            {"base_parameters", baseParameters},
            {"screened_cells", screenedCells},
            {"model_form_cells", modelFormCells},
            {"groups", gapMap.groups},
            {"runs",
             {{"gap_map", {{"requested", gapMap.runs.requested}, {"simulated", gapMap.runs.simulated}, {"cached", gapMap.runs.cached}}},
              {"screening", {{"requested", runs.requested}, {"simulated", runs.simulated}, {"cached", runs.cached}}}}},
            {"wall_s", wall_s},
            {"warnings", gapMap.warnings}};
}

void writeDiagnosis(const DiagnosisResult& result, const std::filesystem::path& folder) {
    writeGapMap(result.gapMap, folder);
    const auto json = folder / "diagnosis.json";
    writeFileAtomically(json, jsonText(result.toJson(), 2, json.string()) + "\n");
    writeFileAtomically(folder / "diagnosis.txt", result.summary);
}

}  // namespace petiolab::app
