#include "app/cli/StudyCommand.h"

#include <memory>
#include <ostream>

#include "app/cli/StudyAnalyseCommand.h"
#include "app/workflow/StudyChecker.h"
#include "app/workflow/StudyImporter.h"
#include "core/Error.h"

namespace petiolab::app {

namespace {

void addImport(CLI::App& study, CliContext& ctx) {
    auto options = std::make_shared<StudyImportOptions>();
    auto* cmd = study.add_subcommand("import", "Build a study folder from the lab's specimen table (one row per test)");
    cmd->add_option("table", options->table, "Specimen table CSV (columns id, part, moisture_group, moisture_pct, "
                                              "direction, length_mm, span_mm, grip_mm, test, speed, speed_unit, curve_file, image_file)")
        ->required();
    cmd->add_option("--out", options->outFolder, "Study folder to create")->required();
    cmd->add_option("--title", options->title, "Study title (default: the table's name)");
    cmd->add_flag("--overwrite", options->overwrite, "Replace an existing study.json in --out");
    cmd->callback([options, &ctx] {
        const StudyImportResult r = importStudyTable(*options);
        for (const auto& w : r.warnings) ctx.feedback.warning(w);
        ctx.out << "imported " << r.study.specimens.size() << " specimens, " << r.study.tests.size() << " tests, "
                << r.study.images.size() << " images into " << options->outFolder.string() << "\n";
    });
}

void addCheck(CLI::App& study, CliContext& ctx) {
    auto folder = std::make_shared<std::filesystem::path>();
    auto* cmd = study.add_subcommand("check", "List every problem of a study folder; exit non-zero if any error");
    cmd->add_option("folder", *folder, "Study folder")->required();
    cmd->callback([folder, &ctx] {
        const StudyCheckReport report = checkStudy(*folder);
        for (const auto& p : report.problems) {
            ctx.out << (p.severity == StudyProblem::Severity::Error ? "error: " : "warning: ");
            if (!p.where.empty() && p.message.rfind(p.where, 0) != 0) ctx.out << p.where << ": ";
            ctx.out << p.message << "\n";
        }
        ctx.out << report.errorCount() << " error(s), " << report.warningCount() << " warning(s)\n";
        if (report.errorCount() > 0)
            throw Error("study check found " + std::to_string(report.errorCount()) + " error(s) in " + folder->string());
    });
}

}  // namespace

void addStudyCommand(CLI::App& app, CliContext& context) {
    auto* study = app.add_subcommand("study", "Import, check and analyse a study folder");
    study->require_subcommand(1);
    addImport(*study, context);
    addCheck(*study, context);
    addStudyAnalyseCommand(*study, context);
}

}  // namespace petiolab::app
