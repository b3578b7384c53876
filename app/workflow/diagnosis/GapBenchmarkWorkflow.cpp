#include "app/workflow/diagnosis/GapBenchmarkWorkflow.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "app/workflow/sample/SampleRandom.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonReader.h"
#include "core/JsonText.h"
#include "core/SignificantDigits.h"
#include "core/StudyIO.h"

namespace petiolab::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string caseName(int index) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "case-%03d", index);
    return buf;
}

std::vector<std::string> truthsOf(const GapBenchmarkOptions& o) {
    std::vector<std::string> effects = o.effects.empty() ? continuumTruthEffectNames() : o.effects;
    for (const auto& e : effects) (void)continuumTruthEffectRange(e);  // an unknown name fails before any case
    return effects;
}

// What must match for a folder's cases to be resumed: the truths, every
// parameter of the studies' design and how they are diagnosed.
json designJson(const GapBenchmarkOptions& o) {
    const ContinuumTruthParameters& p = o.design;
    const DiagnosisOptions& d = o.diagnosis;
    return {{"seed", o.seed},
            {"diagnosis",
             {{"preset", d.gapMap.preset}, {"replicates", d.gapMap.replicates}, {"phases", d.gapMap.phases},
              {"false_discovery_rate", d.gapMap.falseDiscoveryRate}, {"effects", d.effects},
              {"refit_candidates", d.refitCandidates}, {"refit_steps", d.refitSteps},
              {"bootstrap_replicates", d.bootstrapReplicates}, {"model_form_limit", d.modelFormLimit}}},
            {"effects", truthsOf(o)},
            {"generator", "continuum truth with one effect (app/workflow/sample/ContinuumTruthEffect.h)"},
            {"design",
             {{"radius_mm", p.radius_mm}, {"length_mm", p.length_mm}, {"span_mm", p.span_mm}, {"grip_mm", p.grip_mm},
              {"E_MPa", p.youngs_MPa}, {"poisson", p.poisson}, {"tensile_strength_MPa", p.tensileStrength_MPa},
              {"shear_strength_MPa", p.shearStrength_MPa}, {"moisture_groups", p.moistureGroups},
              {"tension_per_group", p.tensionPerGroup}, {"bending_per_group", p.bendingPerGroup},
              {"torsion_per_group_and_direction", p.torsionPerGroupAndDirection},
              {"modulus_scatter_cv", p.modulusScatterCv}, {"strength_scatter_cv", p.strengthScatterCv},
              {"radius_scatter_cv", p.radiusScatterCv}, {"noise_fraction", p.noiseFraction},
              {"tension_speed_factors", p.tensionSpeedFactors}}}};
}

json readJson(const fs::path& file) { return parseJsonText(readTextFile(file), file.string()); }

fitting::GapBenchmarkOutcome outcomeOf(const GapBenchmarkCasePlan& plan, const DiagnosisResult& r) {
    fitting::GapBenchmarkOutcome o;
    o.truth = plan.truth.name;
    o.verdict = r.verdict;
    if (r.verdict != "none") o.ranked.push_back(r.verdict);
    for (const auto& e : r.rankedEffects())
        if (e != r.verdict) o.ranked.push_back(e);
    auto take = [&o](const ShrinkResult& x) {
        if (o.shrinkMeasured || !x.measured() || x.effect != o.truth) return;
        o.shrinkMeasured = true;
        o.heldOutShrink = x.measure.shrink;
        o.shrinkLow = x.measure.low;
        o.shrinkHigh = x.measure.high;
    };
    for (const auto& x : r.refits) take(x);
    take(r.shrink);
    if (!o.shrinkMeasured) o.heldOutShrink = std::numeric_limits<double>::quiet_NaN();
    return o;
}

GapBenchmarkCase caseFromJson(const json& j, const GapBenchmarkCasePlan& plan, const std::string& file) {
    try {
        GapBenchmarkCase c;
        c.plan = plan;
        c.resumed = true;
        const json& o = j.at("outcome");
        c.outcome.truth = o.at("truth").get<std::string>();
        c.outcome.verdict = o.at("verdict").get<std::string>();
        c.outcome.ranked = o.at("ranked").get<std::vector<std::string>>();
        c.outcome.shrinkMeasured = o.at("held_out_shrink").is_number();
        c.outcome.heldOutShrink = c.outcome.shrinkMeasured ? o.at("held_out_shrink").get<double>()
                                                           : std::numeric_limits<double>::quiet_NaN();
        if (c.outcome.shrinkMeasured) {
            c.outcome.shrinkLow = o.at("held_out_interval").at(0).get<double>();
            c.outcome.shrinkHigh = o.at("held_out_interval").at(1).get<double>();
        }
        c.runsRequested = j.at("runs").at("requested").get<int>();
        c.runsSimulated = j.at("runs").at("simulated").get<int>();
        c.wall_s = j.at("wall_s").get<double>();
        return c;
    } catch (const json::exception& e) {
        throw Error(std::string("a case's result is broken (") + e.what() + "); delete it to run the case again", file);
    }
}

// Generates the case's study unless the folder holds it already (from the
// same plan), the truth going to answers/, outside the study.
Study caseStudy(const GapBenchmarkOptions& options, const GapBenchmarkCasePlan& plan, const fs::path& studyDir,
                const fs::path& answerFile) {
    bool have = fs::is_regular_file(studyDir / "study.json") && fs::is_regular_file(answerFile);
    if (have) {
        try {
            have = readJson(answerFile).at("plan") == plan.toJson();
        } catch (const std::exception&) {
            have = false;  // a half-written or edited answer: the study is made again
        }
    }
    if (!have) {
        fs::remove_all(studyDir);
        ContinuumTruthParameters p = options.design;
        p.seed = plan.studySeed;
        p.effect = plan.truth;
        NullFeedback quiet;
        ContinuumTruthStudy s = generateContinuumTruthStudy(p, quiet);
        writeContinuumTruthStudy(s, p, studyDir);
        std::error_code ec;
        fs::create_directories(answerFile.parent_path(), ec);
        const json answer{{"plan", plan.toJson()}, {"ground_truth", s.groundTruth}};
        writeFileAtomically(answerFile, jsonText(answer, 1, answerFile.string()) + "\n");
        fs::remove(studyDir / "ground_truth.json", ec);
    }
    return loadStudy(studyDir, true);
}

std::string percent(double v) { return std::isfinite(v) ? significantDigits(100.0 * v) + " %" : std::string("n/a"); }

std::string summaryOf(const GapBenchmarkResult& r, const GapBenchmarkOptions& o) {
    std::ostringstream s;
    s << "gap benchmark: " << r.cases.size() << " case(s), seed " << o.seed
      << ", truth: beam and shaft theory with one effect or none (continuum truth)\n";
    for (const auto& c : r.cases) {
        s << "  " << caseName(c.plan.index) << "  truth " << c.plan.truth.name;
        if (c.plan.truth.name != "none")
            s << " (" << significantDigits(c.plan.truth.magnitude) << ": "
              << continuumTruthEffectRange(c.plan.truth.name).meaning << ")";
        s << "  verdict " << c.outcome.verdict;
        if (c.outcome.shrinkMeasured)
            s << "  held-out shrink of the truth's effect " << percent(c.outcome.heldOutShrink) << " ("
              << percent(c.outcome.shrinkLow) << " to " << percent(c.outcome.shrinkHigh) << ")";
        if (c.resumed) s << "  [resumed]";
        s << "\n";
    }
    const auto& sc = r.score;
    s << "confusion matrix (rows: truth, columns: verdict):\n" << sc.table();
    s << "top-1 accuracy " << percent(sc.top1) << ", top-2 " << percent(sc.top2) << " over " << sc.effectCases
      << " case(s) with an effect; false alarms " << percent(sc.falseAlarmRate) << " of " << sc.effectFreeCases
      << " effect-free case(s)\n";
    s << "mean held-out shrink where the right effect was refitted: " << percent(sc.meanHeldOutShrink) << " over "
      << sc.shrinkCases << " case(s), " << sc.halvedCases << " of them at least halved\n";
    s << "runs: " << r.runsRequested << " requested, " << r.runsSimulated << " simulated; wall time "
      << significantDigits(r.wall_s) << " s (the cases' own, resumed ones included: " << significantDigits(r.casesWall_s)
      << " s)\n";
    return s.str();
}

}  // namespace

ContinuumTruthParameters GapBenchmarkOptions::defaultDesign() {
    ContinuumTruthParameters p;
    p.tensionPerGroup = p.bendingPerGroup = p.torsionPerGroupAndDirection = 6;
    p.tensionSpeedFactors = {1.0, 10.0};  // a lab's fast and slow tension: rate can be told
    return p;
}

json GapBenchmarkCasePlan::toJson() const {
    return {{"case", index}, {"effect", truth.name}, {"magnitude", truth.magnitude}, {"study_seed", studySeed}};
}

json GapBenchmarkCase::toJson() const {
    const auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
    return {{"plan", plan.toJson()},
            {"outcome",
             {{"truth", outcome.truth},
              {"verdict", outcome.verdict},
              {"ranked", outcome.ranked},
              {"held_out_shrink", outcome.shrinkMeasured ? number(outcome.heldOutShrink) : json(nullptr)},
              {"held_out_interval", outcome.shrinkMeasured ? json{outcome.shrinkLow, outcome.shrinkHigh} : json(nullptr)},
              {"correct", outcome.verdict == outcome.truth}}},
            {"runs", {{"requested", runsRequested}, {"simulated", runsSimulated}}},
            {"wall_s", wall_s},
            {"resumed", resumed}};
}

json GapBenchmarkResult::toJson() const {
    json cs = json::array();
    for (const auto& c : cases) cs.push_back(c.toJson());
    return {{"score", score.toJson()},
            {"cases", cs},
            {"truth", "continuum: beam and shaft theory with one effect of the catalogue or none"},
            {"runs", {{"requested", runsRequested}, {"simulated", runsSimulated}}},
            {"wall_s", wall_s},
            {"cases_wall_s", casesWall_s}};
}

GapBenchmarkCasePlan planGapBenchmarkCase(const GapBenchmarkOptions& options, int index) {
    const std::vector<std::string> truths = truthsOf(options);
    const std::size_t cycle = truths.size() + 2;  // every effect once, none twice
    const std::size_t slot = static_cast<std::size_t>(index) % cycle;
    GapBenchmarkCasePlan plan;
    plan.index = index;
    SampleRandom rnd = SampleRandom::stream(options.seed, 1000000 + static_cast<std::uint64_t>(index));
    plan.studySeed = static_cast<std::uint64_t>(rnd.uniform() * 4294967296.0) + 1;
    if (slot < truths.size()) {
        plan.truth.name = truths[slot];
        const ContinuumTruthEffectRange range = continuumTruthEffectRange(plan.truth.name);
        plan.truth.magnitude = rnd.uniform(range.low, range.high);
    }
    return plan;
}

GapBenchmarkResult runGapBenchmark(const GapBenchmarkOptions& options, Simulator& simulator,
                                   const fitting::SimulatorFactory& factory, const CaseCalibrator& calibrate,
                                   Feedback& feedback) {
    const auto start = std::chrono::steady_clock::now();
    if (options.cases < 1) throw Error("gap benchmark: at least one case");
    if (options.folder.empty()) throw Error("gap benchmark: no folder given");
    const json design = designJson(options);
    const fs::path manifest = options.folder / "gap_benchmark.json";
    std::error_code ec;
    if (fs::is_regular_file(manifest)) {
        if (readJson(manifest) != design)
            throw Error("the folder holds a benchmark of another seed, truths or design; give another folder", manifest.string());
    } else {
        if (fs::is_directory(options.folder, ec) && !fs::is_empty(options.folder, ec))
            throw Error("the folder is not empty and holds no gap benchmark (gap_benchmark.json)", options.folder.string());
        fs::create_directories(options.folder, ec);
        if (ec) throw Error("cannot create folder: " + ec.message(), options.folder.string());
        writeFileAtomically(manifest, jsonText(design, 1, manifest.string()) + "\n");
    }

    GapBenchmarkResult r;
    std::vector<fitting::GapBenchmarkOutcome> outcomes;
    for (int i = 0; i < options.cases; ++i) {
        feedback.throwIfCancelled();
        SubFeedback caseFeedback(feedback, static_cast<double>(i) / options.cases, static_cast<double>(i + 1) / options.cases);
        const GapBenchmarkCasePlan plan = planGapBenchmarkCase(options, i);
        const fs::path caseDir = options.folder / caseName(i);
        const fs::path resultFile = caseDir / "result.json";
        GapBenchmarkCase c;
        bool done = false;
        if (fs::is_regular_file(resultFile)) {
            const json j = readJson(resultFile);
            if (j.contains("plan") && j.at("plan") == plan.toJson()) {
                c = caseFromJson(j, plan, resultFile.string());
                done = true;
            }
        }
        if (!done) {
            const auto caseStart = std::chrono::steady_clock::now();
            feedback.message(caseName(i) + ": truth " + plan.truth.name);
            c.plan = plan;
            const Study study = caseStudy(options, plan, caseDir / "study", options.folder / "answers" / (caseName(i) + ".json"));
            SubFeedback calibrationFeedback(caseFeedback, 0.0, 0.4);
            const CaseCalibration calibration = calibrate(study, calibrationFeedback);
            DiagnosisOptions d = options.diagnosis;
            d.gapMap.parameters = calibration.optimum;
            SubFeedback diagnosisFeedback(caseFeedback, 0.4, 1.0);
            const DiagnosisResult diagnosis = runDiagnosis(study, simulator, factory, d, diagnosisFeedback);
            writeDiagnosis(diagnosis, study.folder / "diagnosis");
            c.outcome = outcomeOf(plan, diagnosis);
            c.runsRequested = calibration.runs.requested + diagnosis.gapMap.runs.requested + diagnosis.runs.requested;
            c.runsSimulated = calibration.runs.simulated + diagnosis.gapMap.runs.simulated + diagnosis.runs.simulated;
            c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - caseStart).count();
            writeFileAtomically(resultFile, jsonText(c.toJson(), 1, resultFile.string()) + "\n");
            feedback.message(caseName(i) + ": verdict " + c.outcome.verdict);
        }
        r.runsRequested += c.resumed ? 0 : c.runsRequested;
        r.runsSimulated += c.resumed ? 0 : c.runsSimulated;
        r.casesWall_s += c.wall_s;
        outcomes.push_back(c.outcome);
        r.cases.push_back(std::move(c));
    }
    r.score = fitting::scoreGapBenchmark(outcomes);
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.summary = summaryOf(r, options);
    return r;
}

}  // namespace petiolab::app
