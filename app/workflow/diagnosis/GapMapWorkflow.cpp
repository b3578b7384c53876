#include "app/workflow/diagnosis/GapMapWorkflow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "app/workflow/StudyAnalysis.h"
#include "app/workflow/calibration/CalibrationTargets.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonText.h"
#include "core/SignificantDigits.h"
#include "core/TestKindTraits.h"
#include "fitting/calibration/Calibration.h"
#include "fitting/calibration/LabFeaturePool.h"

namespace petiolab::app {

namespace fs = std::filesystem;

namespace {

// Seeds of the gap map's runs: their own stage, apart from the calibration's
// (stages 1-4 x 10) and validation's (5).
constexpr int kGapMapStage = 6;

// The lab's speed of a test in its own units, the group key's speed.
std::string speedLabel(const TestRecord& r) {
    if (!r.rateSi) return "";
    if (traitsOf(r.kind).angular) return significantDigits(*r.rateSi * 180.0 / std::numbers::pi * 60.0) + " °/min";
    return significantDigits(*r.rateSi * 60e3) + " mm/min";
}

// The phase's feature name for a test kind.
std::string phaseFeature(const std::string& phase, TestKind kind) {
    const bool torsion = traitsOf(kind).angular;
    if (phase == "toe") return torsion ? "toe_deg" : "toe_mm";
    if (phase == "slope") return slopeFeature(kind);
    if (phase == "knee") return "knee_fraction";
    if (phase == "peak") return peakFeature(kind);
    if (phase == "peak_position") return peakPositionFeature(kind);
    if (phase == "post_peak_energy") return "post_peak_energy_mJ";
    throw Error("gap map: unknown phase '" + phase + "' (expected toe, slope, knee, peak, peak_position or post_peak_energy)");
}

struct GroupOfTests {
    fitting::GapGroup key;
    TestKind kind = TestKind::Tension;
    std::vector<const TestAnalysis*> tests;
};

std::string summaryOf(const GapMapWorkflowResult& r) {
    std::ostringstream o;
    const auto& m = r.map;
    o << "gap map: " << r.groups.size() << " group(s), " << m.cells.size() << " cell(s), " << m.tested
      << " testable; " << m.discrepant << " discrepant at a false discovery rate of "
      << significantDigits(100.0 * m.falseDiscoveryRate) << " %\n";
    std::vector<const fitting::GapCell*> flagged;
    for (const auto& c : m.cells)
        if (c.discrepant) flagged.push_back(&c);
    std::sort(flagged.begin(), flagged.end(),
              [](const fitting::GapCell* a, const fitting::GapCell* b) { return std::abs(a->t) > std::abs(b->t); });
    for (const auto* c : flagged) {
        o << "  " << c->group.label() << " " << c->feature << (c->contrast.empty() ? "" : " (" + c->contrast + ")")
          << ": model " << significantDigits(c->modelMean, 4) << " vs lab " << significantDigits(c->labMean, 4);
        if (std::isfinite(c->gapPercent)) o << " (" << (c->gapPercent > 0 ? "+" : "") << significantDigits(c->gapPercent) << " %)";
        else o << " (gap " << significantDigits(c->gap) << " " << c->gapUnit() << ")";
        o << ", t = " << significantDigits(c->t) << ", q = " << significantDigits(c->q) << "\n";
    }
    if (flagged.empty()) o << "  no cell differs from the lab by more than its scatter\n";
    for (const auto& n : r.notTestable) o << "not testable: " << n.effect << ": " << n.why << "\n";
    o << r.runs.requested << " run(s): " << r.runs.simulated << " simulated, " << r.runs.cached << " from the cache; "
      << significantDigits(r.wall_s) << " s\n";
    return o.str();
}

}  // namespace

const std::vector<std::string>& gapPhases() {
    static const std::vector<std::string> phases = {"toe", "slope", "knee", "peak", "peak_position", "post_peak_energy"};
    return phases;
}

std::vector<std::string> effectNames(const std::vector<ParameterSpec>& specs) {
    std::vector<std::string> names;
    for (const auto& p : specs)
        if (!p.effect.empty() && std::find(names.begin(), names.end(), p.effect) == names.end()) names.push_back(p.effect);
    return names;
}

std::string cellKey(const fitting::GapCell& c) { return c.group.label() + "\n" + c.feature + "\n" + c.contrast; }

std::map<std::string, double> modelCellsAt(const GapMapInputs& in, const fitting::StageRun& run, double fdr) {
    std::vector<fitting::GapSample> samples = in.samples;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        samples[i].model.clear();
        const auto it = run.values.find(in.targets[i].id());
        if (it != run.values.end() && std::isfinite(it->second)) samples[i].model.push_back(it->second);
    }
    fitting::GapMapOptions o;
    o.falseDiscoveryRate = fdr;
    std::map<std::string, double> out;
    for (const auto& c : fitting::buildGapMap(samples, o).cells) out[cellKey(c)] = c.modelOnScale;
    return out;
}

std::vector<NotTestable> effectsNotTestable(const Study& study, const std::vector<ParameterSpec>& specs) {
    std::map<TestKind, std::set<double>> speeds;
    std::set<std::string> moistureGroups;
    std::set<double> moistureContents;
    std::set<TwistDirection> torsionDirections;
    bool clamped = false;
    for (const auto& t : study.tests) {
        if (t.rateSi) speeds[t.kind].insert(*t.rateSi);
        clamped = clamped || traitsOf(t.kind).gripped;
        if (const Specimen* s = study.findSpecimen(t.specimenId)) {
            if (!s->moistureGroup.empty()) moistureGroups.insert(s->moistureGroup);
            if (s->moisturePct) moistureContents.insert(*s->moisturePct);
            if (traitsOf(t.kind).angular) torsionDirections.insert(s->direction);
        }
    }
    // Kinds at different speeds strain at different rates too, so the rate
    // is untestable only with one kind at one speed.
    bool twoSpeeds = speeds.size() > 1;
    for (const auto& [kind, v] : speeds) twoSpeeds = twoSpeeds || v.size() > 1;
    std::vector<NotTestable> out;
    for (const auto& name : effectNames(specs)) {
        std::string why;
        if (name == "rate" && !twoSpeeds) why = "one test kind, every test at one speed (or none recorded)";
        else if (name == "moisture" && moistureGroups.size() < 2) why = "every specimen in one moisture group";
        else if (name == "moisture" && moistureContents.size() < 2)
            why = "no moisture content recorded (specimens' moisture_pct), or one for all";
        else if (name == "helical_fibres" &&
                 !(torsionDirections.count(TwistDirection::Left) && torsionDirections.count(TwistDirection::Right)))
            why = "no torsion tests in both directions";
        else if (name == "grip_compliance" && !clamped) why = "no clamped test (tension or torsion)";
        else if (name == "section_shape" && study.images.empty()) why = "the study has no section image";
        if (!why.empty()) out.push_back({name, why});
    }
    return out;
}

GapMapWorkflowResult runGapMap(const Study& study, Simulator& simulator, const fitting::SimulatorFactory& factory,
                               const GapMapWorkflowOptions& options, Feedback& feedback) {
    const auto start = std::chrono::steady_clock::now();
    if (options.replicates < 1) throw Error("gap map: at least one seed per group");
    const std::vector<std::string> phases = options.phases.empty() ? gapPhases() : options.phases;
    for (const auto& p : phases) (void)phaseFeature(p, TestKind::Tension);  // an unknown phase fails before any run

    GapMapWorkflowResult r;
    StudyAnalysisOptions ao;
    ao.analyseImages = !study.images.empty();
    NullFeedback quiet;
    const StudyAnalysisResult analysis = analyseStudy(study, ao, quiet);
    feedback.throwIfCancelled();

    // The lab's design: every analysed test in its group.
    std::map<std::string, GroupOfTests> groups;
    std::vector<std::string> order;
    std::map<std::string, std::string> groupOfTest;  // test id -> group label
    for (const auto& t : analysis.tests) {
        if (!t.error.empty()) {
            r.warnings.push_back("test " + t.testId + " left out: " + t.error);
            continue;
        }
        const TestRecord* rec = nullptr;
        for (const auto& x : study.tests)
            if (x.id == t.testId) rec = &x;
        if (!rec) continue;
        fitting::GapGroup g;
        g.kind = toString(t.kind);
        g.part = t.part;
        g.moistureGroup = t.moistureGroup;
        g.direction = traitsOf(t.kind).angular ? t.direction : "";
        g.speed = speedLabel(*rec);
        g.speedSi = rec->rateSi.value_or(0.0);
        const std::string label = g.label();
        auto [it, fresh] = groups.emplace(label, GroupOfTests{g, t.kind, {}});
        if (fresh) order.push_back(label);
        it->second.tests.push_back(&t);
        groupOfTest[t.testId] = label;
    }
    if (groups.empty()) throw Error("gap map: the study has no analysed test");

    // One virtual test per group, its targets one per phase.
    std::vector<fitting::CalibrationTarget> targets;
    for (const auto& label : order) {
        GroupOfTests& group = groups.at(label);
        double moisture = 0;
        int withMoisture = 0;
        for (const TestAnalysis* t : group.tests)
            if (const Specimen* s = study.findSpecimen(t->specimenId); s && s->moisturePct) {
                moisture += *s->moisturePct;
                ++withMoisture;
            }
        if (withMoisture == static_cast<int>(group.tests.size())) group.key.moisturePct = moisture / withMoisture;
        TargetOptions to;
        to.radius_m = options.radius_m;
        to.radiusKind = options.radiusKind;
        to.extentMargin = 0.5;  // far enough past the failure for the work after the peak
        to.include = [&groupOfTest, label](const TestAnalysis& t) {
            const auto it = groupOfTest.find(t.testId);
            return it != groupOfTest.end() && it->second == label;
        };
        std::vector<std::string> specs;
        for (const auto& p : phases) specs.push_back(toString(group.kind) + "." + phaseFeature(p, group.kind));
        for (auto& t : measuredTargets(study, analysis, specs, to)) {
            t.test = label;  // one run per group
            // The specimens' own record, for an effect of moisture.
            if (std::isfinite(group.key.moisturePct)) t.request.protocol.moisturePct = group.key.moisturePct;
            targets.push_back(std::move(t));
        }
        r.groups.push_back(label);
    }

    fitting::RunPoolOptions po;
    po.jobs = options.jobs;
    po.cacheFolder = study.folder / "diagnosis" / "cache";
    fitting::LabFeaturePool analysed(simulator, factory, po);
    fitting::RunPool& pool = analysed.pool();
    feedback.message("gap map: " + std::to_string(order.size()) + " group(s) x " + std::to_string(options.replicates) +
                     " seed(s)");
    const fitting::CalibrationStage stage = fitting::runAt(pool, options.parameters, targets, options.preset,
                                                           options.replicates, options.seed, kGapMapStage, feedback,
                                                           nullptr, /*allowMissing=*/true);
    feedback.throwIfCancelled();

    std::vector<fitting::GapSample> samples;
    for (const auto& target : targets) {
        const GroupOfTests& group = groups.at(target.test);
        fitting::GapSample s;
        s.group = group.key;
        s.feature = target.feature;
        for (const auto& p : phases)
            if (phaseFeature(p, group.kind) == target.feature) s.phase = p;
        for (const TestAnalysis* t : group.tests)
            if (const auto v = labFeature(*t, target.feature); v && std::isfinite(*v)) {
                s.lab.push_back(*v);
                s.labTests.push_back(t->testId);
            }
        for (const auto& run : stage.runs)
            if (const auto it = run.values.find(target.id()); it != run.values.end() && std::isfinite(it->second))
                s.model.push_back(it->second);
        samples.push_back(s);
        r.inputs.samples.push_back(std::move(s));
    }
    r.inputs.targets = targets;
    if (stage.analysis.contains("runs_without_a_value"))
        for (const auto& x : stage.analysis["runs_without_a_value"])
            r.warnings.push_back("a run of " + x.value("target", std::string()) + " gave no value: " +
                                 x.value("why", std::string()));
    fitting::GapMapOptions mo;
    mo.falseDiscoveryRate = options.falseDiscoveryRate;
    r.map = fitting::buildGapMap(samples, mo);
    r.notTestable = effectsNotTestable(study, simulator.parameterSpecs());
    r.runs = pool.stats();
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.summary = summaryOf(r);
    return r;
}

nlohmann::json GapMapWorkflowResult::toJson() const {
    nlohmann::json notJson = nlohmann::json::array();
    for (const auto& n : notTestable) notJson.push_back({{"effect", n.effect}, {"why", n.why}});
    return {{"gap_map", map.toJson()},
            {"groups", groups},
            {"not_testable", notJson},
            {"runs", {{"requested", runs.requested}, {"simulated", runs.simulated}, {"cached", runs.cached}}},
            {"wall_s", wall_s},
            {"warnings", warnings}};
}

void writeGapMap(const GapMapWorkflowResult& result, const fs::path& folder) {
    const fs::path json = folder / "gap_map.json";
    writeFileAtomically(json, jsonText(result.toJson(), 2, json.string()) + "\n");
    writeFileAtomically(folder / "gap_map.csv", result.map.toCsv());
    writeFileAtomically(folder / "gap_map.txt", result.summary);
}

}  // namespace petiolab::app
