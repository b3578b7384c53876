#include "app/cli/OptimiseCommand.h"

#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include <cmath>
#include <iomanip>
#include <memory>
#include <optional>
#include <ostream>

#include <nlohmann/json.hpp>

#include "app/cli/DesignFileOptions.h"
#include "core/Error.h"
#include "fitting/doe/ResponseOptimiser.h"

namespace petiolab::app {

namespace {

struct OptimiseCliOptions {
    DesignFileOptions file;
    std::optional<double> target;
    std::string goal;  // empty: target when --target is given
    std::string bounds = "coded";
    double radius = 0.0;
    int starts = 32;
    std::uint64_t seed = 1;
};

}  // namespace

void addOptimiseCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<OptimiseCliOptions>();
    auto* cmd = app.add_subcommand("optimise", "Find the optima or the target solutions of a fitted response surface");
    cmd->alias("optimize");
    addDesignFileOptions(*cmd, o->file, "auto");
    cmd->add_option("--target", o->target, "Response value to hit (e.g. 0 for a relative error)")
        ->check(checks::finite());
    cmd->add_option("--goal", o->goal, "max, min or target (default: target when --target is given)")
        ->check(CLI::IsMember({"max", "min", "target"}));
    cmd->add_option("--bounds", o->bounds, "coded (the box |x| <= 1) or sphere")
        ->check(CLI::IsMember({"coded", "sphere"}))
        ->capture_default_str();
    cmd->add_option("--radius", o->radius, "Sphere radius in coded units (default: the design's axial distance)")
        ->check(checks::positive());
    cmd->add_option("--starts", o->starts, "Random starts besides the 3^k grid")
        ->check(checks::integerBetween(0, 100000))
        ->capture_default_str();
    cmd->add_option("--seed", o->seed, "Seed of the random starts")->capture_default_str();
    cmd->callback([o, &ctx] {
        const LoadedDesign d = loadAndFit(o->file, ctx);
        fitting::OptimiserParams p;
        const std::string goal = o->goal.empty() ? (o->target ? "target" : "max") : o->goal;
        p.goal = fitting::parseOptimiseGoal(goal);
        if (p.goal == fitting::OptimiseGoal::Target) {
            if (!o->target) throw Error("--goal target needs --target VALUE");
            p.target = *o->target;
        }
        p.region = fitting::parseRegionShape(o->bounds);
        p.radius = o->radius > 0 ? o->radius
                   : d.check.measuredAlpha ? *d.check.measuredAlpha
                                           : std::sqrt(static_cast<double>(d.data.factorNames.size()));
        p.randomStarts = o->starts;
        p.seed = o->seed;
        p.coding = d.data.coding;
        ctx.feedback.setLabel("optimise");
        const fitting::OptimiserResult r = fitting::ResponseOptimiser::optimise(d.fit, p, ctx.feedback);
        if (o->file.json) {
            nlohmann::json j = r;
            j["factors"] = d.data.factorNames;
            j["response"] = d.data.responseName;
            j["goal"] = goal;
            j["bounds"] = o->bounds;
            if (p.region == fitting::RegionShape::Sphere) j["radius"] = p.radius;
            ctx.out << j.dump(2) << "\n";
            return;
        }
        ctx.out << r.solutions.size() << " distinct solution(s) from " << r.starts << " starts\n";
        int rank = 1;
        for (const auto& s : r.solutions) {
            ctx.out << std::setw(3) << rank++ << ".";
            for (std::size_t i = 0; i < s.actual.size(); ++i)
                ctx.out << "  " << d.data.factorNames[i] << " = " << std::setprecision(6) << s.actual[i] << " ("
                        << std::setprecision(4) << s.coded[i] << ")";
            ctx.out << "  predicted " << std::setprecision(6) << s.predicted << "  desirability "
                    << std::setprecision(4) << s.desirability << (s.onBoundary ? "  on boundary" : "") << "\n";
        }
    });
}

}  // namespace petiolab::app
