#include "app/cli/CalibrateCommand.h"

#include <cmath>
#include <memory>
#include <ostream>
#include <sstream>

#include "app/cli/DesignFileOptions.h"  // splitList
#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include "app/workflow/calibration/CalibrationWorkflow.h"
#include "core/Error.h"
#include "core/StudyIO.h"
#include "sim/DemSimulator.h"
#include "sim/ModelParameters.h"
#include "sim/Packing.h"

namespace petiolab::app {

namespace {

struct CalibrateOptions {
    std::filesystem::path study;
    std::string targets;   // empty: every test kind's slope, peak and peak position
    std::string factors;   // names of the factors given in --ranges
    std::string ranges = "data";  // data | study | name:low:high,...
    std::string holdout = "auto";
    std::string base = CalibrationWorkflowOptions::kDefaultBasePreset;
    std::string preset = "coarse";
    int replicates = 1;
    int jobs = 0;
    std::uint64_t seed = 1;
    double radius_mm = 0.0;  // 0 = the study's sections
    std::string packing;  // empty = the resolution preset's
    bool noIdentifiability = false;
    bool json = false;
};

void run(const CalibrateOptions& o, CliContext& ctx) {
    CalibrationWorkflowOptions w;
    w.targets = splitList(o.targets);
    w.holdout = splitList(o.holdout);
    if (w.holdout.empty()) w.holdout = {"auto"};
    if (o.ranges == "data" || o.ranges == "study") {
        w.ranges = o.ranges;
        if (!o.factors.empty()) throw Error("--factors picks among the factors of an explicit --ranges name:low:high,...");
    } else {
        w.factors = fitting::parseFactorList(o.ranges);
        if (!o.factors.empty()) {
            std::vector<fitting::CalibrationFactor> chosen;
            for (const auto& name : splitList(o.factors)) {
                bool found = false;
                for (const auto& f : w.factors)
                    if (f.name == name) {
                        chosen.push_back(f);
                        found = true;
                    }
                if (!found) throw Error("--factors: '" + name + "' has no range; give it in --ranges name:low:high");
            }
            w.factors = chosen;
        }
    }
    if (o.replicates < 1) throw Error("--replicates must be at least 1");
    w.base = sim::loadPreset(o.base);
    for (const auto& f : w.factors)
        if (!w.base.values.count(f.name))
            throw Error("factor '" + f.name + "' is not a parameter of the base set '" + o.base + "'");
    if (!o.packing.empty()) {
        sim::parsePackingKind(o.packing);  // a bad name fails here, not in the first run
        w.base.options["packing"] = o.packing;  // part of every run's cache key
    }
    w.preset = o.preset;
    w.replicates = o.replicates;
    w.jobs = o.jobs;
    w.seed = o.seed;
    if (o.radius_mm < 0 || !std::isfinite(o.radius_mm))
        throw Error("--radius-mm must be positive (or 0 for the study's sections)");
    w.radius_m = o.radius_mm * 1e-3;
    w.radiusKind = "as given (--radius-mm)";
    w.identifiability = !o.noIdentifiability;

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
    cmd->add_option("--targets", o->targets,
                    "Calibration targets <test>.<feature>[:weight], comma separated (default: every test kind's slope, "
                    "peak and position of the peak, weighted by the inverse variance of their group means)");
    cmd->add_option("--ranges", o->ranges,
                    "Factors and ranges: data (start and ranges from the study's moduli and strengths, default), "
                    "study (the paper's Table 3) or name:low:high,... in SI");
    cmd->add_option("--factors", o->factors, "Factor names among those of --ranges name:low:high,...");
    cmd->add_option("--holdout", o->holdout,
                    "Validation: auto (leave one test kind out, default), none, test kinds or <test>.<feature> "
                    "(held out of the calibration), or a group part=..., moisture_group=..., direction=...");
    cmd->add_option("--base", o->base, "Preset with every other model parameter")->capture_default_str();
    cmd->add_option("--preset", o->preset, "Resolution preset: coarse, default, fine");
    cmd->add_option("--replicates", o->replicates, "Packing seeds per design point (pure error)")
        ->check(checks::integerBetween(1, 100));
    cmd->add_option("--jobs", o->jobs, "Concurrent runs (default: cores)")->check(checks::integerBetween(0, 1024));
    cmd->add_option("--seed", o->seed, "Base seed");
    cmd->add_option("--radius-mm", o->radius_mm,
                    "Radius of the circular model section (mm); default: the equal-area circle of the study's "
                    "sections (analysed images, else section records)")
        ->check(checks::positive());
    cmd->add_option("--packing", o->packing,
                    "Specimen packing hcp|sc|random (default: the preset's); replicates need random, a lattice "
                    "does not change with the seed");
    cmd->add_flag("--no-identifiability", o->noIdentifiability,
                  "Skip the sensitivity runs at the optimum (no confidence intervals, no undetermined parameters)");
    cmd->add_flag("--json", o->json, "Machine-readable result on stdout");
    cmd->callback([o, &ctx] { run(*o, ctx); });
}

}  // namespace petiolab::app
