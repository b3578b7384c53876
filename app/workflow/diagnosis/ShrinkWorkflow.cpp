#include "app/workflow/diagnosis/ShrinkWorkflow.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <sstream>

#include "core/Error.h"
#include "core/SignificantDigits.h"
#include "fitting/calibration/Calibration.h"

namespace petiolab::app {

namespace {

// Every cell's lab side on its scale (GapCell::modelOnScale - gap), with the
// model's side set to a stand-in value per sample (any value: the lab's
// side does not depend on it).
std::map<std::string, double> labCells(std::vector<fitting::GapSample> samples, double fdr) {
    samples.erase(std::remove_if(samples.begin(), samples.end(), [](const auto& s) { return s.lab.empty(); }),
                  samples.end());
    if (samples.empty()) return {};
    for (auto& s : samples) s.model = {s.lab.front()};
    fitting::GapMapOptions o;
    o.falseDiscoveryRate = fdr;
    std::map<std::string, double> out;
    for (const auto& c : fitting::buildGapMap(samples, o).cells)
        if (std::isfinite(c.gap)) out[cellKey(c)] = c.modelOnScale - c.gap;
    return out;
}

// The test behind a sample's i-th lab value (its index where not recorded).
std::string testOf(const fitting::GapSample& s, std::size_t i) {
    return i < s.labTests.size() ? s.labTests[i] : "#" + std::to_string(i);
}

// The samples with only the lab values of tests `keep` accepts.
template <class Keep>
std::vector<fitting::GapSample> restricted(const std::vector<fitting::GapSample>& samples, Keep keep) {
    std::vector<fitting::GapSample> out = samples;
    for (auto& s : out) {
        fitting::GapSample kept = s;
        kept.lab.clear();
        kept.labTests.clear();
        for (std::size_t i = 0; i < s.lab.size(); ++i)
            if (keep(s, testOf(s, i))) {
                kept.lab.push_back(s.lab[i]);
                kept.labTests.push_back(testOf(s, i));
            }
        s = std::move(kept);
    }
    return out;
}

// The lab's tests of every group resampled with replacement: one draw of
// tests per group, shared by its features (a specimen's slope and peak travel
// together); a feature a drawn test has no value of does without it.
std::vector<fitting::GapSample> resampled(const std::vector<fitting::GapSample>& samples, std::mt19937_64& rng) {
    std::map<std::string, std::vector<std::string>> tests;  // group -> its tests, in order
    for (const auto& s : samples) {
        auto& t = tests[s.group.label()];
        for (std::size_t i = 0; i < s.lab.size(); ++i)
            if (std::find(t.begin(), t.end(), testOf(s, i)) == t.end()) t.push_back(testOf(s, i));
    }
    std::map<std::string, std::vector<std::string>> draw;
    for (const auto& [group, t] : tests) {
        if (t.empty()) continue;
        std::uniform_int_distribution<std::size_t> pick(0, t.size() - 1);
        auto& d = draw[group];
        for (std::size_t i = 0; i < t.size(); ++i) d.push_back(t[pick(rng)]);
    }
    std::vector<fitting::GapSample> out = samples;
    for (auto& s : out) {
        const auto it = draw.find(s.group.label());
        if (it == draw.end()) continue;
        std::map<std::string, double> value;
        for (std::size_t i = 0; i < s.lab.size(); ++i) value[testOf(s, i)] = s.lab[i];
        s.lab.clear();
        s.labTests.clear();
        for (const auto& id : it->second)
            if (const auto v = value.find(id); v != value.end()) {
                s.lab.push_back(v->second);
                s.labTests.push_back(id);
            }
    }
    return out;
}

// The folds: which tests each holds out (see the header).
struct Fold {
    std::string name;
    std::set<std::string> heldOut;  // test ids
};

std::vector<Fold> foldsOf(const std::vector<fitting::GapSample>& samples) {
    for (const auto level : {&fitting::GapGroup::moistureGroup, &fitting::GapGroup::part}) {
        std::map<std::string, std::set<std::string>> byLevel;
        for (const auto& s : samples)
            for (std::size_t i = 0; i < s.lab.size(); ++i) byLevel[s.group.*level].insert(testOf(s, i));
        byLevel.erase("");
        if (byLevel.size() < 2) continue;
        std::vector<Fold> out;
        const std::string what = level == &fitting::GapGroup::moistureGroup ? "moisture group " : "part ";
        for (auto& [name, held] : byLevel) out.push_back({what + name, std::move(held)});
        return out;
    }
    // Halves: every other test of each group, in the study's order.
    std::map<std::string, std::vector<std::string>> tests;
    for (const auto& s : samples) {
        auto& t = tests[s.group.label()];
        for (std::size_t i = 0; i < s.lab.size(); ++i)
            if (std::find(t.begin(), t.end(), testOf(s, i)) == t.end()) t.push_back(testOf(s, i));
    }
    std::vector<Fold> out{{"half 1 of the tests", {}}, {"half 2 of the tests", {}}};
    for (const auto& [group, t] : tests)
        for (std::size_t i = 0; i < t.size(); ++i) out[i % 2].heldOut.insert(t[i]);
    return out;
}

double valueAt(const std::map<std::string, double>& m, const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

std::map<std::string, double> pointOf(const fitting::EffectRefitStep& step, const ScreenedCells& screened,
                                      const ShrinkEffect& effect, const std::vector<ParameterSpec>& specs,
                                      const ParameterSet& calibrated) {
    std::map<std::string, double> p;
    for (std::size_t k = 0; k < screened.baseParameters.size(); ++k) {
        const std::string& name = screened.baseParameters[k];
        p[name] = calibrated.get(name) * std::exp(step.baseLogStep(static_cast<Eigen::Index>(k)));
    }
    for (std::size_t j = 0; j < effect.effects.size(); ++j)
        for (const auto& s : specs)
            if (s.effect == effect.effects[j])
                p[s.name] = s.nullValue + step.magnitudes(static_cast<Eigen::Index>(j)) * (s.typical - s.nullValue);
    return p;
}

// "1.45", or "1.2, 0.3" for effects refitted together.
std::string magnitudesText(const fitting::EffectRefitStep& step) {
    std::string t;
    for (Eigen::Index j = 0; j < step.magnitudes.size(); ++j) t += (j ? ", " : "") + significantDigits(step.magnitudes(j));
    return t.empty() ? significantDigits(step.magnitude) : t;
}

// The first group of each kind and twist direction among `subset`'s tests,
// with its lab curve and the two runs' (one run per distinct test, in order).
std::vector<HeldOutCurve> heldOutCurves(const std::vector<fitting::CalibrationTarget>& subset,
                                        const std::vector<SimulationResult>& baseline,
                                        const std::vector<SimulationResult>& withEffect, const std::string& fold) {
    std::vector<const fitting::CalibrationTarget*> firsts;  // one per distinct test, in the runs' order
    for (const auto& t : subset)
        if (std::none_of(firsts.begin(), firsts.end(), [&t](const auto* f) { return f->test == t.test; }))
            firsts.push_back(&t);
    std::vector<HeldOutCurve> out;
    std::set<std::pair<TestKind, TwistDirection>> shown;
    for (std::size_t j = 0; j < firsts.size() && j < baseline.size() && j < withEffect.size(); ++j) {
        const fitting::CalibrationTarget& t = *firsts[j];
        if (!shown.insert({t.request.protocol.kind, t.request.protocol.direction}).second) continue;
        HeldOutCurve c;
        c.group = t.test;
        c.fold = fold;
        c.kind = t.request.protocol.kind;
        if (t.measuredCurve) c.measured = *t.measuredCurve;
        c.baseline = baseline[j].curve;
        c.withEffect = withEffect[j].curve;
        out.push_back(std::move(c));
    }
    return out;
}

nlohmann::json foldJson(const ShrinkFold& f) {
    return {{"held_out", f.heldOut},
            {"held_out_cells", f.heldOutCells},
            {"fitted_cells", f.step.fittedCells},
            {"magnitude_of_typical", f.step.magnitude},
            {"magnitudes_of_typical", std::vector<double>(f.step.magnitudes.data(), f.step.magnitudes.data() + f.step.magnitudes.size())},
            {"magnitude_clipped", f.step.magnitudeClipped},
            {"parameters", f.parameters},
            {"notes", f.step.notes}};
}

nlohmann::json measureJson(const fitting::ShrinkMeasure& m) {
    return {{"cells", m.cells},
            {"loss_before", m.lossBefore},
            {"loss_after", m.lossAfter},
            {"chi_square_before", m.chiSquareBefore},
            {"chi_square_after", m.chiSquareAfter},
            {"shrink", m.shrink},
            {"interval", {m.low, m.high}},
            {"bootstrap_replicates", m.replicates}};
}

}  // namespace

ShrinkResult measureHeldOutShrink(const GapMapWorkflowResult& gapMap, const ScreenedCells& screened,
                                  const ShrinkEffect& effect, const std::vector<ParameterSpec>& specs,
                                  const ParameterSet& calibrated, fitting::RunPool& pool, const ShrinkRunOptions& o,
                                  Feedback& feedback) {
    const auto n = static_cast<Eigen::Index>(screened.cells.size());
    if (screened.z.size() != n || screened.base.rows() != n || effect.change.rows() != n ||
        effect.change.cols() != static_cast<Eigen::Index>(effect.effects.size()))
        throw Error("shrink: the screening's matrices do not have one row per cell and one column per effect");
    ShrinkResult r;
    r.effect = effect.name;
    r.effectNames = effect.effects;
    r.isVerdict = effect.isVerdict;
    const std::vector<fitting::GapSample>& samples = gapMap.inputs.samples;
    const double fdr = o.falseDiscoveryRate;
    std::vector<Fold> folds = foldsOf(samples);
    folds.erase(std::remove_if(folds.begin(), folds.end(), [](const Fold& f) { return f.heldOut.empty(); }), folds.end());
    if (folds.size() < 2) {
        r.note = "the study has too few tests to hold any out of the refit, so no shrink is claimed";
        r.effect.clear();
        return r;
    }

    // Standardised gaps of the screened cells against a set of lab values, at
    // a model's cells: NaN where the lab side has no such cell.
    auto gaps = [&](const std::map<std::string, double>& lab, const std::map<std::string, double>& model) {
        Eigen::VectorXd g(n);
        for (Eigen::Index i = 0; i < n; ++i) {
            const fitting::GapCell& c = *screened.cells[static_cast<std::size_t>(i)];
            const std::string key = cellKey(c);
            g(i) = (valueAt(model, key) - valueAt(lab, key)) / c.standardError;
        }
        return g;
    };
    auto refit = [&](const Eigen::VectorXd& zf) {
        std::vector<int> fitted;
        Eigen::VectorXd z = zf;
        for (Eigen::Index i = 0; i < n; ++i) {
            if (std::isfinite(z(i))) fitted.push_back(static_cast<int>(i));
            else z(i) = 0.0;
        }
        fitting::EffectRefitOptions ro;
        ro.huberCap = o.huberCap;
        return fitting::refitWithEffects(z, screened.base, effect.change, fitted, effect.reach, ro, screened.baseParameters);
    };

    // The model's cells at `point` for the groups `inGroup` accepts, at the
    // screening's one seed.
    const std::vector<fitting::CalibrationTarget>& targets = gapMap.inputs.targets;
    int simulations = 0;
    const int totalSimulations = static_cast<int>(folds.size() + 1) * std::max(1, o.refitSteps);
    auto simulateAt = [&](const std::map<std::string, double>& point, const std::function<bool(const std::string&)>& inGroup,
                          std::vector<SimulationResult>* runs = nullptr) {
        std::vector<fitting::CalibrationTarget> subset;
        for (std::size_t i = 0; i < targets.size(); ++i)
            if (inGroup(samples[i].group.label())) subset.push_back(targets[i]);
        SubFeedback fb(feedback, static_cast<double>(simulations) / totalSimulations,
                       static_cast<double>(simulations + 1) / totalSimulations);
        ++simulations;
        const fitting::CalibrationStage stage =
            fitting::evaluateAtOneSeed(pool, calibrated, subset, o.preset, o.seed, o.stage, {point}, fb, runs);
        feedback.throwIfCancelled();
        return stage.runs.empty() ? std::map<std::string, double>{} : modelCellsAt(gapMap.inputs, stage.runs.front(), fdr);
    };
    // The groups a fold's held-out tests (or its kept ones) lie in.
    auto groupsOf = [&](const Fold& f, bool heldOut) {
        std::set<std::string> groups;
        for (const auto& sample : samples)
            for (std::size_t i = 0; i < sample.lab.size(); ++i)
                if ((f.heldOut.count(testOf(sample, i)) > 0) == heldOut) groups.insert(sample.group.label());
        return groups;
    };
    // A chord step: the same sensitivities from the last step's simulated
    // cells, so the refit corrects its own linearisation: the gap there
    // less what the last step was predicted to do, solved afresh.
    auto chord = [&](const Eigen::VectorXd& zAt, const fitting::EffectRefitStep& last) {
        Eigen::VectorXd z = zAt - screened.base * last.baseLogStep;
        if (last.magnitudes.size() > 0) z -= effect.change * last.magnitudes;
        return refit(z);
    };

    std::vector<std::map<std::string, double>> points;
    std::vector<std::map<std::string, double>> heldLab, keptLab;
    for (const Fold& f : folds) {
        const auto kept = restricted(samples, [&](const fitting::GapSample&, const std::string& id) { return !f.heldOut.count(id); });
        const auto held = restricted(samples, [&](const fitting::GapSample&, const std::string& id) { return f.heldOut.count(id) > 0; });
        heldLab.push_back(labCells(held, fdr));
        keptLab.push_back(labCells(kept, fdr));
        ShrinkFold fold;
        fold.heldOut = f.name;
        fold.heldOutCells = static_cast<int>(heldLab.back().size());
        fold.step = refit(gaps(keptLab.back(), screened.at0));
        fold.parameters = pointOf(fold.step, screened, effect, specs, calibrated);
        points.push_back(fold.parameters);
        r.folds.push_back(std::move(fold));
    }
    const std::map<std::string, double> labAll = labCells(samples, fdr);
    r.refittedModel.heldOut = "none (every test: in-sample)";
    r.refittedModel.step = refit(gaps(labAll, screened.at0));
    r.refittedModel.parameters = pointOf(r.refittedModel.step, screened, effect, specs, calibrated);
    points.push_back(r.refittedModel.parameters);

    feedback.message("shrink: " + effect.name + " refitted without each of " + std::to_string(folds.size()) +
                     " fold(s) of tests, simulated");
    // Further steps: each fold's point simulated on the groups of its kept
    // tests only (never the held-out ones: they must not steer the refit),
    // the refit on every test on every group.
    for (int step = 1; step < o.refitSteps; ++step) {
        for (std::size_t k = 0; k < folds.size(); ++k) {
            const std::set<std::string> keptGroups = groupsOf(folds[k], false);
            const auto cells = simulateAt(points[k], [&](const std::string& g) { return keptGroups.count(g) > 0; });
            ShrinkFold& fold = r.folds[k];
            fold.step = chord(gaps(keptLab[k], cells), fold.step);
            fold.step.notes.push_back("step " + std::to_string(step + 1) + ": from the simulated cells of step " +
                                      std::to_string(step));
            fold.parameters = points[k] = pointOf(fold.step, screened, effect, specs, calibrated);
        }
        const auto cells = simulateAt(points.back(), [](const std::string&) { return true; });
        r.refittedModel.step = chord(gaps(labAll, cells), r.refittedModel.step);
        r.refittedModel.parameters = points.back() = pointOf(r.refittedModel.step, screened, effect, specs, calibrated);
    }
    // The final points: a fold's only for the groups its held-out tests lie
    // in (a moisture group held out: a third of the runs); the refit on every
    // test, for every group.
    std::vector<std::map<std::string, double>> at;
    for (std::size_t k = 0; k < points.size(); ++k) {
        if (k < folds.size()) {
            const std::set<std::string> heldGroups = groupsOf(folds[k], true);
            const auto inHeld = [&heldGroups](const std::string& g) { return heldGroups.count(g) > 0; };
            std::vector<SimulationResult> runs;
            at.push_back(simulateAt(points[k], inHeld, &runs));
            // Curves beside the calibrated model's at the same seed (the
            // screening's runs: from the cache where there is one).
            std::vector<fitting::CalibrationTarget> subset;
            for (std::size_t i = 0; i < targets.size(); ++i)
                if (inHeld(samples[i].group.label())) subset.push_back(targets[i]);
            std::vector<SimulationResult> baseline;
            NullFeedback quiet;
            fitting::evaluateAtOneSeed(pool, calibrated, subset, o.preset, o.seed, o.stage, {{}}, quiet, &baseline);
            for (auto& c : heldOutCurves(subset, baseline, runs, folds[k].name)) r.curves.push_back(std::move(c));
        } else {
            at.push_back(simulateAt(points[k], [](const std::string&) { return true; }));
        }
    }

    // The held-out rows: (fold, cell) where the fold's tests make the cell.
    std::vector<std::pair<std::size_t, Eigen::Index>> rows;
    std::vector<double> before, after;
    for (std::size_t k = 0; k < folds.size(); ++k) {
        const Eigen::VectorXd b = gaps(heldLab[k], screened.at0), a = gaps(heldLab[k], at[k]);
        for (Eigen::Index i = 0; i < n; ++i) {
            if (!std::isfinite(b(i)) || !std::isfinite(a(i))) continue;
            const fitting::GapCell& c = *screened.cells[static_cast<std::size_t>(i)];
            ShrinkCellRow row;
            row.test = c.group.label();
            row.feature = c.feature;
            row.phase = c.phase;
            row.contrast = c.contrast;
            row.scale = c.scale;
            row.fold = folds[k].name;
            row.zBefore = b(i);
            row.zAfter = a(i);
            row.gapBefore = b(i) * c.standardError;
            row.gapAfter = a(i) * c.standardError;
            before.push_back(b(i));
            after.push_back(a(i));
            rows.emplace_back(k, i);
            r.cells.push_back(std::move(row));
        }
    }
    if (r.cells.empty()) {
        r.note = "no held-out cell had a value before and after the refit";
        return r;
    }

    // The bootstrap over the held-out specimens: each replicate's lab side
    // against the fold's own, in each cell's standard errors.
    std::mt19937_64 rng(o.seed * 0x9E3779B97F4A7C15ull + 13);
    const int replicates = std::max(0, o.bootstrapReplicates);
    Eigen::MatrixXd shift = Eigen::MatrixXd::Zero(replicates, static_cast<Eigen::Index>(rows.size()));
    for (int rep = 0; rep < replicates; ++rep) {
        std::vector<std::map<std::string, double>> labB;
        for (const Fold& f : folds)
            labB.push_back(labCells(resampled(restricted(samples, [&](const fitting::GapSample&, const std::string& id) {
                                                  return f.heldOut.count(id) > 0;
                                              }),
                                              rng),
                                    fdr));
        for (std::size_t j = 0; j < rows.size(); ++j) {
            const auto [k, i] = rows[j];
            const fitting::GapCell& c = *screened.cells[static_cast<std::size_t>(i)];
            const std::string key = cellKey(c);
            const double v = valueAt(labB[k], key);
            if (std::isfinite(v)) shift(rep, static_cast<Eigen::Index>(j)) = (v - heldLab[k].at(key)) / c.standardError;
        }
    }
    fitting::ShrinkOptions so;
    so.lossCap = o.huberCap;
    auto vec = [](const std::vector<double>& v) {
        return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
    };
    r.measure = fitting::measureShrink(vec(before), vec(after), shift, so);
    // In-sample: the full refit against every test.
    const Eigen::VectorXd ib = gaps(labAll, screened.at0), ia = gaps(labAll, at.back());
    std::vector<double> inBefore, inAfter;
    for (Eigen::Index i = 0; i < n; ++i)
        if (std::isfinite(ib(i)) && std::isfinite(ia(i))) {
            inBefore.push_back(ib(i));
            inAfter.push_back(ia(i));
        }
    if (!inBefore.empty())
        r.inSample = fitting::measureShrink(vec(inBefore), vec(inAfter),
                                            Eigen::MatrixXd(0, static_cast<Eigen::Index>(inBefore.size())), so);
    return r;
}

bool sameHeldOutCells(const ShrinkResult& a, const ShrinkResult& b) {
    if (a.cells.size() != b.cells.size()) return false;
    for (std::size_t i = 0; i < a.cells.size(); ++i) {
        const ShrinkCellRow &x = a.cells[i], &y = b.cells[i];
        if (x.test != y.test || x.feature != y.feature || x.contrast != y.contrast || x.fold != y.fold) return false;
    }
    return true;
}

std::string rankRefitsAndChooseVerdict(std::vector<ShrinkResult>& refits, const fitting::EffectScreeningResult& screening,
                                       const ShrinkResult* baseOnly) {
    std::stable_sort(refits.begin(), refits.end(), [](const ShrinkResult& a, const ShrinkResult& b) {
        if (a.measured() != b.measured()) return a.measured();
        return a.measure.shrink > b.measure.shrink;
    });
    const bool control = baseOnly && baseOnly->measured();
    for (auto& x : refits)
        if (control && x.measured() && sameHeldOutCells(x, *baseOnly)) {
            x.beyondControl = fitting::compareWithControl(x.measure, baseOnly->measure);
            x.comparedWithControl = x.beyondControl.paired;
        }
    bool anyMeasured = false;
    for (const auto& x : refits) {
        anyMeasured = anyMeasured || x.measured();
        if (!x.measured()) continue;
        // Beyond the control: paired over the same replicates where the two
        // were measured on the same cells, else their intervals apart.
        const bool beatsControl = !control || (x.comparedWithControl ? x.beyondControl.low > 0.0
                                                                     : x.measure.low > baseOnly->measure.high);
        for (const auto& s : screening.ranking)
            if (s.effect == x.effect && s.beatsScatter && x.measure.low > 0.0 && beatsControl) return x.effect;
    }
    return anyMeasured ? std::string("none") : screening.verdict;
}

nlohmann::json ShrinkResult::rowsJson() const {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& c : cells)
        rows.push_back({{"test", c.test},
                        {"feature", c.feature},
                        {"phase", c.phase},
                        {"contrast", c.contrast},
                        {"scale", c.scale},
                        {"gap_before", c.gapBefore},
                        {"gap_after", c.gapAfter},
                        {"z_before", c.zBefore},
                        {"z_after", c.zAfter},
                        {"held_out", true},
                        {"fold", c.fold}});
    return rows;
}

nlohmann::json ShrinkResult::curvesJson() const {
    // At most 200 points a curve: enough to see, small enough for diagnosis.json.
    auto thin = [](const Curve& c) {
        nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
        const std::size_t n = c.size(), step = std::max<std::size_t>(1, (n + 199) / 200);
        for (std::size_t i = 0; i < n; i += step) {
            x.push_back(std::abs(c.x[i]));
            y.push_back(std::abs(c.y[i]));
        }
        return nlohmann::json{{"x_si", x}, {"y_si", y}};
    };
    nlohmann::json out = nlohmann::json::array();
    for (const auto& c : curves)
        out.push_back({{"group", c.group},
                       {"fold", c.fold},
                       {"kind", toString(c.kind)},
                       {"effect", effect},
                       {"measured", thin(c.measured)},
                       {"baseline", thin(c.baseline)},
                       {"with_effect", thin(c.withEffect)},
                       {"units", "SI: m or rad; N or N m (magnitudes)"}});
    return out;
}

nlohmann::json ShrinkResult::summaryJson() const {
    nlohmann::json j = {{"effect", effect.empty() ? nlohmann::json(nullptr) : nlohmann::json(effect)},
                        {"effects", effectNames},
                        {"is_verdict", isVerdict},
                        {"method", "held out by fold (moisture group, else part, else halves of each group's tests); per "
                                   "fold Gauss-Newton steps of the base parameters and the effect's magnitude on the other "
                                   "folds' cells (the first linearised from the screening, each further one from the cells "
                                   "simulated at the last), then simulated on the held-out tests; squared standardised gaps "
                                   "capped at 10 standard errors; percentile "
                                   "bootstrap over the lab's specimens"}};
    if (!note.empty()) j["note"] = note;
    if (!measured()) return j;
    nlohmann::json f = nlohmann::json::array();
    for (const auto& x : folds) f.push_back(foldJson(x));
    j["folds"] = f;
    j["held_out"] = measureJson(measure);
    j["refitted_model"] = foldJson(refittedModel);
    j["in_sample"] = measureJson(inSample);
    j["in_sample"]["note"] = "the refit's gap on the cells it was fitted on: not a shrink";
    if (comparedWithControl)
        j["beyond_control"] = {{"gain", beyondControl.gain},
                               {"interval", {beyondControl.low, beyondControl.high}},
                               {"bootstrap_replicates", beyondControl.replicates},
                               {"meaning", "share of the held-out gap the control (base parameters refitted alone) "
                                           "leaves that this refit closes, paired over the same replicates"}};
    return j;
}

std::string ShrinkResult::summary() const {
    std::ostringstream o;
    if (!measured()) {
        o << "shrink: " << (note.empty() ? "not measured" : note) << "\n";
        return o.str();
    }
    const char* role = effectNames.size() > 1 ? " (refitted together: the tests cannot tell them apart)"
                       : isVerdict            ? " (the verdict)"
                                              : " (a candidate that is not the verdict)";
    o << "shrink with " << effect << role
      << ", on " << measure.cells << " held-out cell(s):\n"
      << "  gap (capped squares) " << significantDigits(measure.lossBefore) << " -> " << significantDigits(measure.lossAfter)
      << ", shrink " << significantDigits(100.0 * measure.shrink) << " % (" << significantDigits(100.0 * measure.low)
      << " to " << significantDigits(100.0 * measure.high) << " %, bootstrap over the held-out specimens, " << measure.replicates
      << " replicates)\n";
    if (comparedWithControl)
        o << "  beyond the control: closes " << significantDigits(100.0 * beyondControl.gain) << " % ("
          << significantDigits(100.0 * beyondControl.low) << " to " << significantDigits(100.0 * beyondControl.high)
          << " %) of the held-out gap the base parameters refitted alone leave\n";
    for (const auto& f : folds)
        o << "  without " << f.heldOut << ": magnitude " << magnitudesText(f.step) << " x typical from "
          << f.step.fittedCells << " cell(s)" << (f.step.notes.empty() ? "" : "; " + f.step.notes.front()) << "\n";
    o << "  refitted on every cell: magnitude " << magnitudesText(refittedModel.step)
      << " x typical; in-sample gap " << significantDigits(inSample.lossBefore) << " -> "
      << significantDigits(inSample.lossAfter) << " (not a shrink)\n";
    return o.str();
}

}  // namespace petiolab::app
