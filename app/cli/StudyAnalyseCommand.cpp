#include "app/cli/StudyAnalyseCommand.h"

#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include <memory>
#include <ostream>

#include "app/workflow/StudyAnalysis.h"
#include "core/Error.h"
#include "core/StudyIO.h"

namespace petiolab::app {

namespace {

struct AnalyseArgs {
    std::filesystem::path folder;
    std::filesystem::path out;
    bool json = false;
    double K_mm4 = 0.0;
    bool preferThinWall = false;
    bool noModels = false;
};

}  // namespace

void addStudyAnalyseCommand(CLI::App& study, CliContext& ctx) {
    auto args = std::make_shared<AnalyseArgs>();
    auto* cmd = study.add_subcommand("analyse", "Analyse every curve: features, moduli, group table and two-way ANOVA");
    cmd->alias("analyze");
    cmd->add_option("folder", args->folder, "Study folder")->required();
    cmd->add_option("--out", args->out, "Folder for the CSV/JSON results and summary.txt (default: STUDY/analysis)");
    cmd->add_flag("--json", args->json, "Print the full analysis as JSON on stdout");
    cmd->add_option("--K-mm4", args->K_mm4, "Torsion constant K (mm⁴) for every specimen, overriding section results")
        ->check(checks::positive());
    cmd->add_flag("--prefer-thin-wall", args->preferThinWall, "Use K_thin = U t³/3 rather than the Saint-Venant K");
    cmd->add_flag("--no-models", args->noModels, "Skip the full-curve model fits (faster)");
    cmd->callback([args, &ctx] {
        ctx.feedback.setLabel("loading study");
        const Study s = loadStudy(args->folder);
        StudyAnalysisOptions options;
        if (args->K_mm4 > 0) options.userK_mm4 = args->K_mm4;
        options.preferThinWall = args->preferThinWall;
        options.curve.fitModels = !args->noModels;
        ctx.feedback.setLabel("analysing " + std::to_string(s.tests.size()) + " tests");
        if (s.tests.empty()) throw Error("the study has no tests to analyse", (args->folder / "study.json").string());
        const StudyAnalysisResult r = analyseStudy(s, options, ctx.feedback);
        // A run that analysed nothing it was asked to is a failure, not an
        // exit 0 with "90 could not be analysed" in a summary (issue 16); the
        // earlier results folder is left as it was.
        std::size_t analysed = 0;
        for (const auto& t : r.tests) analysed += t.error.empty();
        if (analysed == 0) {
            for (std::size_t i = 0; i < r.tests.size() && i < 5; ++i)
                ctx.feedback.warning(r.tests[i].testId + ": " + r.tests[i].error);
            throw Error("none of the " + std::to_string(r.tests.size()) +
                        " tests could be analysed (first errors above); nothing was written");
        }
        const auto out = args->out.empty() ? args->folder / "analysis" : args->out;
        writeStudyAnalysis(r, out);
        if (args->json)
            ctx.out << r.toJson().dump(2) << "\n";
        else
            ctx.out << r.summaryText() << "\nresults written to " << out.string() << "\n";
    });
}

}  // namespace petiolab::app
