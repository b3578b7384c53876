#include "app/cli/GapBenchmarkCommand.h"

#include <memory>
#include <ostream>

#include "app/cli/DesignFileOptions.h"  // splitList
#include "app/cli/OptionChecks.h"
#include "app/workflow/calibration/CalibrationWorkflow.h"
#include "app/workflow/diagnosis/GapBenchmarkWorkflow.h"
#include "core/AtomicFile.h"
#include "core/JsonText.h"
#include "sim/DemModel.h"
#include "sim/DemSimulator.h"
#include "sim/ModelParameters.h"

namespace petiolab::app {

namespace {

struct GapBenchmarkCliOptions {
    std::filesystem::path out;  // empty: gap-benchmark-seed<S>
    int cases = 30;
    std::uint64_t seed = 1;
    std::string preset = "coarse";
    std::string effects;        // empty: the catalogue
    int perGroup = 6;
    int replicates = 2;
    int refit = 2;
    int bootstrap = 400;
    int jobs = 0;
    bool json = false;
};

void run(const GapBenchmarkCliOptions& o, CliContext& ctx) {
    (void)sim::resolutionPreset(o.preset);  // a bad name fails here, not after the first study is made
    GapBenchmarkOptions b;
    b.folder = o.out.empty() ? std::filesystem::path("gap-benchmark-seed" + std::to_string(o.seed)) : o.out;
    b.cases = o.cases;
    b.seed = o.seed;
    b.effects = splitList(o.effects);
    b.design.tensionPerGroup = b.design.bendingPerGroup = b.design.torsionPerGroupAndDirection = o.perGroup;
    b.diagnosis.refitCandidates = o.refit;
    b.diagnosis.bootstrapReplicates = o.bootstrap;
    b.diagnosis.gapMap.preset = o.preset;
    b.diagnosis.gapMap.replicates = o.replicates;
    b.diagnosis.gapMap.jobs = o.jobs;
    b.diagnosis.gapMap.seed = o.seed;

    sim::DemSimulator sim;
    fitting::SimulatorFactory factory = [] { return std::make_unique<sim::DemSimulator>(); };
    // The calibration `petiolab calibrate` runs, without its validation folds
    // and identifiability runs: the diagnosis reads only the optimum.
    CalibrationWorkflowOptions c;
    c.base = sim::loadPreset(CalibrationWorkflowOptions::kDefaultBasePreset);
    c.preset = o.preset;
    c.jobs = o.jobs;
    c.seed = o.seed;
    c.holdout = {"none"};
    c.identifiability = false;
    const CaseCalibrator calibrate = [&](const Study& study, Feedback& feedback) {
        const CalibrationWorkflowResult r = runCalibration(study, sim, factory, c, feedback);
        writeCalibration(r, study.folder / "calibration");
        return CaseCalibration{r.main.result.optimum, r.runs};
    };
    ctx.feedback.setLabel("gap-benchmark");
    const GapBenchmarkResult r = runGapBenchmark(b, sim, factory, calibrate, ctx.feedback);
    const auto summaryJson = b.folder / "gap_benchmark_result.json";
    writeFileAtomically(summaryJson, jsonText(r.toJson(), 1, summaryJson.string()) + "\n");
    writeFileAtomically(b.folder / "gap_benchmark_result.txt", r.summary);
    if (o.json)
        ctx.out << r.toJson().dump(2) << "\n";
    else
        ctx.out << r.summary << "Written to " << b.folder.string() << "\n";
}

}  // namespace

void addGapBenchmarkCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<GapBenchmarkCliOptions>();
    CLI::App* cmd = app.add_subcommand(
        "gap-benchmark",
        "Check the diagnosis blind: generate studies from beam and shaft theory with one effect of the catalogue at a "
        "random magnitude (or none), calibrate and diagnose each with the DEM, and score the verdicts against the "
        "truths (confusion matrix, top-1/top-2 accuracy, false alarms, held-out shrink); resumable");
    cmd->add_option("--cases", o->cases, "Cases; each effect once and none twice per cycle (default 30: 3 per effect, 6 effect-free)")
        ->check(checks::integerBetween(1, 10000));
    cmd->add_option("--seed", o->seed, "Seed of the plan, the studies and the runs");
    cmd->add_option("--out", o->out, "Benchmark folder (default gap-benchmark-seed<S>); an existing one is resumed");
    cmd->add_option("--preset", o->preset, "Resolution preset of calibration and diagnosis: coarse, default, fine");
    cmd->add_option("--effects", o->effects, "Truths drawn from, comma separated (default: the whole catalogue)");
    cmd->add_option("--per-group", o->perGroup, "Tests per kind, moisture group (and torsion direction) of each study")
        ->check(checks::integerBetween(2, 100));
    cmd->add_option("--replicates", o->replicates, "Packing seeds per group in the diagnosis")
        ->check(checks::integerBetween(1, 100));
    cmd->add_option("--refit", o->refit, "Candidates refitted for real per diagnosis")->check(checks::integerBetween(1, 20));
    cmd->add_option("--bootstrap", o->bootstrap, "Bootstrap replicates of each held-out shrink's interval")
        ->check(checks::integerBetween(0, 100000));
    cmd->add_option("--jobs", o->jobs, "Concurrent runs (default: cores)")->check(checks::integerBetween(0, 1024));
    cmd->add_flag("--json", o->json, "Machine-readable result on stdout");
    cmd->callback([o, &ctx] { run(*o, ctx); });
}

}  // namespace petiolab::app
