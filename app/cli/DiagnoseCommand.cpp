#include "app/cli/DiagnoseCommand.h"

#include <memory>
#include <ostream>

#include "app/cli/DesignFileOptions.h"  // splitList
#include "app/cli/OptionChecks.h"
#include "app/workflow/diagnosis/DiagnosisWorkflow.h"
#include "core/Error.h"
#include "core/StudyIO.h"
#include "sim/DemSimulator.h"
#include "sim/ModelParameters.h"

namespace petiolab::app {

namespace {

struct DiagnoseOptions {
    std::filesystem::path study;
    std::filesystem::path params;  // empty: STUDY/calibration/optimum.json
    std::string preset = "coarse";
    std::string phases;            // empty: all
    std::string effects = "all";
    int replicates = 2;
    int jobs = 0;
    std::uint64_t seed = 1;
    double radius_mm = 0.0;
    double fdr = 0.05;
    int refit = 2;
    int refitSteps = 2;
    int bootstrap = 400;
    bool json = false;
};

void run(const DiagnoseOptions& o, CliContext& ctx) {
    const Study study = loadStudy(o.study, true);
    const std::filesystem::path params = o.params.empty() ? study.folder / "calibration" / "optimum.json" : o.params;
    if (!std::filesystem::is_regular_file(params))
        throw Error(o.params.empty() ? "no calibrated model: run `petiolab calibrate " + o.study.string() +
                                           "` first, or give --params FILE.json"
                                     : "--params: no such file",
                    params.string());
    DiagnosisOptions d;
    if (o.effects != "all") d.effects = splitList(o.effects);
    d.refitCandidates = o.refit;
    d.refitSteps = o.refitSteps;
    d.bootstrapReplicates = o.bootstrap;
    GapMapWorkflowOptions& w = d.gapMap;
    w.parameters = sim::readParameterSetFile(params.string());
    w.preset = o.preset;
    w.replicates = o.replicates;
    w.jobs = o.jobs;
    w.seed = o.seed;
    w.radius_m = o.radius_mm * 1e-3;
    w.radiusKind = "as given (--radius-mm)";
    w.falseDiscoveryRate = o.fdr;
    w.phases = splitList(o.phases);
    sim::DemSimulator sim;
    fitting::SimulatorFactory factory = [] { return std::make_unique<sim::DemSimulator>(); };
    ctx.feedback.setLabel("diagnose");
    const DiagnosisResult r = runDiagnosis(study, sim, factory, d, ctx.feedback);
    writeDiagnosis(r, study.folder / "diagnosis");
    if (o.json)
        ctx.out << r.toJson().dump(2) << "\n";
    else
        ctx.out << r.summary << "Written to " << (study.folder / "diagnosis").string() << "\n";
}

}  // namespace

void addDiagnoseCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<DiagnoseOptions>();
    CLI::App* cmd = app.add_subcommand(
        "diagnose", "Where the calibrated model still disagrees with the study's tests (the gap map per test kind, "
                    "specimen group and curve phase, tested against the lab's and the model's scatter) and which "
                    "unmodelled effect it points at (screened, then the top candidates refitted and ranked by how far they "
                    "shrink the gap on held-out tests)");
    cmd->add_option("study", o->study, "Study folder")->required();
    cmd->add_option("--params", o->params, "Calibrated parameter set (default: STUDY/calibration/optimum.json)");
    cmd->add_option("--preset", o->preset, "Resolution preset: coarse, default, fine (use the calibration's)");
    cmd->add_option("--phases", o->phases,
                    "Curve phases compared, comma separated: toe, slope, knee, peak, peak_position, "
                    "post_peak_energy (default: all)");
    cmd->add_option("--effects", o->effects, "Effects screened: all (default) or names, comma separated");
    cmd->add_option("--refit", o->refit, "Candidates refitted for real and measured on held-out tests (default 2)")
        ->check(checks::integerBetween(1, 20));
    cmd->add_option("--refit-steps", o->refitSteps,
                    "Gauss-Newton steps of each refit: 1 = the linearised step from the screening, each further one "
                    "from the cells simulated at the last (default 2)")
        ->check(checks::integerBetween(1, 10));
    cmd->add_option("--bootstrap", o->bootstrap, "Bootstrap replicates of the held-out shrink's interval (default 400)")
        ->check(checks::integerBetween(0, 100000));
    cmd->add_option("--replicates", o->replicates, "Packing seeds per group (the model's own scatter)")
        ->check(checks::integerBetween(1, 100));
    cmd->add_option("--jobs", o->jobs, "Concurrent runs (default: cores)")->check(checks::integerBetween(0, 1024));
    cmd->add_option("--seed", o->seed, "Base seed");
    cmd->add_option("--radius-mm", o->radius_mm,
                    "Radius of the circular model section (mm); default: the equal-area circle of each group's "
                    "sections, as in the calibration")
        ->check(checks::positive());
    cmd->add_option("--fdr", o->fdr, "False discovery rate of the test over the cells")
        ->check(checks::openBetween(0.0, 1.0));
    cmd->add_flag("--json", o->json, "Machine-readable result on stdout");
    cmd->callback([o, &ctx] { run(*o, ctx); });
}

}  // namespace petiolab::app
