#include "app/cli/CalibrateCommand.h"

#include <memory>
#include <ostream>

#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include "app/workflow/calibration/CalibrationSetup.h"
#include "app/workflow/calibration/CalibrationWorkflow.h"
#include "core/StudyIO.h"
#include "sim/DemSimulator.h"

namespace petiolab::app {

namespace {

struct CalibrateOptions {
    std::filesystem::path study;
    CalibrationSetup setup;  // the options below, with their defaults
    bool noIdentifiability = false;
    bool json = false;
};

void run(const CalibrateOptions& o, CliContext& ctx) {
    CalibrationSetup setup = o.setup;
    setup.identifiability = !o.noIdentifiability;
    const CalibrationWorkflowOptions w = calibrationOptions(setup);
    const Study study = loadStudy(o.study, true);
    sim::DemSimulator sim;
    // DemSimulator keeps the last run's report: one instance per worker.
    fitting::SimulatorFactory factory = [] { return std::make_unique<sim::DemSimulator>(); };
    ctx.feedback.setLabel("calibrate");
    const CalibrationWorkflowResult r = runCalibration(study, sim, factory, w, ctx.feedback);
    writeCalibration(r, study.folder / "calibration");
    if (o.json)
        ctx.out << r.toJson().dump(2) << "\n";
    else
        ctx.out << r.summary << "Written to " << (study.folder / "calibration").string() << "\n";
}

}  // namespace

void addCalibrateCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<CalibrateOptions>();
    CLI::App* cmd = app.add_subcommand("calibrate", "Calibrate the bonded-particle model on a study and validate it");
    cmd->add_option("study", o->study, "Study folder")->required();
    cmd->add_option("--targets", o->setup.targets,
                    "Calibration targets <test>.<feature>[:weight], comma separated (default: every test kind's slope, "
                    "peak and position of the peak, weighted by the inverse variance of their group means)");
    cmd->add_option("--ranges", o->setup.ranges,
                    "Factors and ranges: data (start and ranges from the study's moduli and strengths, default), "
                    "study (the paper's Table 3) or name:low:high,... in SI");
    cmd->add_option("--factors", o->setup.factors, "Factor names among those of --ranges name:low:high,...");
    cmd->add_option("--holdout", o->setup.holdout,
                    "Validation: auto (leave one test kind out, default), none, test kinds or <test>.<feature> "
                    "(held out of the calibration), or a group part=..., moisture_group=..., direction=...");
    cmd->add_option("--base", o->setup.base, "Preset with every other model parameter")->capture_default_str();
    cmd->add_option("--preset", o->setup.preset, "Resolution preset: coarse, default, fine");
    cmd->add_option("--replicates", o->setup.replicates, "Packing seeds per design point (pure error)")
        ->check(checks::integerBetween(1, 100));
    cmd->add_option("--jobs", o->setup.jobs, "Concurrent runs (default: cores)")->check(checks::integerBetween(0, 1024));
    cmd->add_option("--seed", o->setup.seed, "Base seed");
    cmd->add_option("--radius-mm", o->setup.radius_mm,
                    "Radius of the circular model section (mm); default: the equal-area circle of the study's "
                    "sections (analysed images, else section records)")
        ->check(checks::positive());
    cmd->add_option("--packing", o->setup.packing,
                    "Specimen packing hcp|sc|random (default: the preset's); replicates need random, a lattice "
                    "does not change with the seed");
    cmd->add_flag("--no-identifiability", o->noIdentifiability,
                  "Skip the sensitivity runs at the optimum (no confidence intervals, no undetermined parameters)");
    cmd->add_flag("--json", o->json, "Machine-readable result on stdout");
    cmd->callback([o, &ctx] { run(*o, ctx); });
}

}  // namespace petiolab::app
