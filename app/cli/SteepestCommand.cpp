#include "app/cli/SteepestCommand.h"

#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include "core/Excerpt.h"
#include <iomanip>
#include <memory>
#include <ostream>

#include <nlohmann/json.hpp>

#include "app/cli/DesignFileOptions.h"
#include "core/Error.h"
#include "fitting/doe/SteepestPath.h"

namespace petiolab::app {

namespace {

struct SteepestCliOptions {
    DesignFileOptions file;
    std::string step;
    int steps = 5;
    bool descent = false;
};

}  // namespace

void addSteepestCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<SteepestCliOptions>();
    auto* cmd = app.add_subcommand("steepest", "Path of steepest ascent or descent from a first-order model");
    addDesignFileOptions(*cmd, o->file, "linear");
    cmd->add_option("--step", o->step, "FACTOR:STEP, the step of one factor in its actual units")->required();
    cmd->add_option("--steps", o->steps, "Number of steps")->check(checks::integerBetween(1, 10000))->capture_default_str();
    cmd->add_flag("--descent", o->descent, "Steepest descent instead of ascent");
    cmd->callback([o, &ctx] {
        const auto colon = o->step.rfind(':');
        if (colon == std::string::npos || colon == 0)
            throw UsageError("--step " + quotedExcerpt(o->step) + ": expected FACTOR:STEP, e.g. time:5");
        fitting::SteepestParams p;
        p.baseFactor = o->step.substr(0, colon);
        std::string why;
        if (!checks::parseFinite(o->step.substr(colon + 1), p.baseStep, why))
            throw UsageError("--step: expected FACTOR:STEP with a finite step, got " + why);
        if (p.baseStep == 0.0) throw UsageError("--step: the step must not be 0");
        p.steps = o->steps;
        p.ascent = !o->descent;
        const LoadedDesign d = loadAndFit(o->file, ctx);
        const fitting::SteepestPath path = fitting::SteepestPath::of(d.fit, d.data.coding, p);
        if (o->file.json) {
            nlohmann::json j = path;
            j["response"] = d.data.responseName;
            j["direction"] = p.ascent ? "ascent" : "descent";
            ctx.out << j.dump(2) << "\n";
            return;
        }
        ctx.out << "step";
        for (const auto& f : path.factors) ctx.out << "," << f << "," << f << "_coded";
        ctx.out << ",predicted\n";
        for (const auto& pt : path.points) {
            ctx.out << pt.step;
            for (std::size_t i = 0; i < pt.actual.size(); ++i)
                ctx.out << "," << std::setprecision(8) << pt.actual[i] << "," << pt.coded[i];
            ctx.out << "," << pt.predicted << "\n";
        }
    });
}

}  // namespace petiolab::app
