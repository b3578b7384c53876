#include "app/cli/TruthStudyCommand.h"

#include <filesystem>
#include <memory>
#include <ostream>
#include <sstream>

#include "app/cli/DesignFileOptions.h"  // splitList
#include "app/workflow/sample/ContinuumTruthStudy.h"
#include "core/Error.h"

namespace petiolab::app {

namespace {

struct TruthStudyCliOptions {
    std::filesystem::path out;
    ContinuumTruthParameters parameters;
    std::string kinds = "tension,bending,torsion";
    int perGroup = 6;
    std::string groups = "I,II,III";
    bool overwrite = false;
};

}  // namespace

void addTruthStudyCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<TruthStudyCliOptions>();
    auto* cmd = app.add_subcommand("truth-study",
                                   "Write a study made from a continuum-mechanics truth (beam and shaft theory, brittle, "
                                   "homogeneous circular section), with its ground truth");
    auto& p = o->parameters;
    cmd->add_option("--out", o->out, "Study folder to create")->required();
    cmd->add_option("--seed", p.seed, "Random seed")->capture_default_str();
    cmd->add_option("--radius-mm", p.radius_mm, "Section radius (mm)")->capture_default_str()->check(CLI::Range(0.2, 50.0));
    cmd->add_option("--length-mm", p.length_mm, "Specimen length (mm)")->capture_default_str()->check(CLI::Range(5.0, 1000.0));
    cmd->add_option("--span-mm", p.span_mm, "Bending span (mm)")->capture_default_str()->check(CLI::Range(1.0, 1000.0));
    cmd->add_option("--youngs-mpa", p.youngs_MPa, "Young's modulus (MPa)")->capture_default_str()->check(CLI::Range(1e-3, 1e5));
    cmd->add_option("--poisson", p.poisson, "Poisson's ratio")->capture_default_str()->check(CLI::Range(0.0, 0.499));
    cmd->add_option("--tensile-mpa", p.tensileStrength_MPa, "Tensile strength (MPa), also the modulus of rupture")
        ->capture_default_str()
        ->check(CLI::Range(1e-5, 1e3));
    cmd->add_option("--shear-mpa", p.shearStrength_MPa, "Shear strength (MPa)")->capture_default_str()->check(CLI::Range(1e-5, 1e3));
    cmd->add_option("--kinds", o->kinds, "Test kinds, comma separated")->capture_default_str();
    cmd->add_option("--per-group", o->perGroup, "Tests per kind, moisture group (and torsion direction)")
        ->capture_default_str()
        ->check(CLI::Range(1, 100));
    cmd->add_option("--groups", o->groups, "Moisture groups, comma separated")->capture_default_str();
    cmd->add_flag("--overwrite", o->overwrite, "Write into a folder that already holds files");
    cmd->callback([o, &ctx] {
        namespace fs = std::filesystem;
        std::error_code ec;
        if (!o->overwrite && fs::is_directory(o->out, ec) && !fs::is_empty(o->out, ec))
            throw Error("folder is not empty; pass --overwrite", o->out.string());
        ContinuumTruthParameters p = o->parameters;
        p.moistureGroups = splitList(o->groups);
        p.tensionPerGroup = p.bendingPerGroup = p.torsionPerGroupAndDirection = 0;
        for (const auto& k : splitList(o->kinds)) {
            const TestKind kind = parseTestKind(k);
            (kind == TestKind::Tension ? p.tensionPerGroup : kind == TestKind::Bending ? p.bendingPerGroup
                                                                                       : p.torsionPerGroupAndDirection) = o->perGroup;
        }
        ContinuumTruthStudy s = generateContinuumTruthStudy(p, ctx.feedback);
        writeContinuumTruthStudy(s, p, o->out);
        ctx.out << "wrote continuum-truth study (seed " << p.seed << "): " << s.study.tests.size() << " tests into "
                << o->out.string() << "\n";
    });
}

}  // namespace petiolab::app
