// `petiolab diagnose` end to end on a small continuum-truth study (one
// moisture group, three tension tests) with the DEM: the files it writes, the
// cells of its one group, every declared effect ranked, a re-run served wholly
// from diagnosis/cache, and the errors of a study without a calibrated model
// and of bad options (an unknown effect among them).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/CliMain.h"
#include "core/AtomicFile.h"
#include "tests/app/CliRun.h"

using namespace petiolab;
using namespace petiolab::app;
namespace fs = std::filesystem;

namespace {

using clitest::Outcome;
using clitest::run;

fs::path smallTruthStudy(const std::string& name) {
    const fs::path d = fs::path(PETIOLAB_BINARY_DIR) / "test-tmp" / "app" / ("diagnose-" + name);
    fs::remove_all(d);
    const Outcome made = run({"truth-study", "--out", d.string(), "--kinds", "tension", "--groups", "I",
                              "--per-group", "3", "--seed", "4"});
    EXPECT_EQ(made.code, kExitOk) << made.err;
    return d;
}

}  // namespace

TEST(DiagnoseCli, WritesTheGapMapAndARerunSimulatesNothing) {
    const fs::path study = smallTruthStudy("files");
    const std::string params = std::string(PETIOLAB_SOURCE_DIR) + "/resources/presets/study-calibrated.json";
    const Outcome first = run({"diagnose", study.string(), "--params", params, "--json"});
    ASSERT_EQ(first.code, kExitOk) << first.err;
    for (const char* f : {"gap_map.json", "gap_map.csv", "gap_map.txt", "diagnosis.json", "diagnosis.txt"})
        EXPECT_TRUE(fs::is_regular_file(study / "diagnosis" / f)) << f;
    const auto j = nlohmann::json::parse(readFile(study / "diagnosis" / "gap_map.json"));
    ASSERT_EQ(j.at("groups").size(), 1u);
    // One group, six phases, no contrast (one direction, speed and moisture group).
    EXPECT_EQ(j.at("gap_map").at("cells").size(), 6u);
    for (const auto& c : j["gap_map"]["cells"]) {
        EXPECT_EQ(c.at("lab_n"), 3);
        EXPECT_EQ(c.at("model_n"), 2) << c.dump();
    }
    EXPECT_EQ(j.at("runs").at("requested"), 2);
    const auto diagnosis = nlohmann::json::parse(first.out);
    EXPECT_EQ(diagnosis.at("gap_map"), j.at("gap_map"));
    // The effects the DEM declares, each ranked or called not testable:
    // shell_core, axial_gradient, grip_compliance, strength_scatter, rate, moisture.
    EXPECT_EQ(diagnosis.at("ranking").size(), 6u);
    EXPECT_TRUE(diagnosis.at("verdict").is_string());

    const Outcome second = run({"diagnose", study.string(), "--params", params, "--json"});
    ASSERT_EQ(second.code, kExitOk) << second.err;
    const auto again = nlohmann::json::parse(second.out);
    EXPECT_EQ(again.at("runs").at("gap_map").at("simulated"), 0);
    EXPECT_EQ(again.at("runs").at("screening").at("simulated"), 0);
    EXPECT_EQ(again.at("gap_map"), j.at("gap_map"));
    fs::remove_all(study);
}

TEST(DiagnoseCli, NeedsACalibratedModelAndValidOptions) {
    const fs::path study = smallTruthStudy("errors");
    const Outcome none = run({"diagnose", study.string()});
    EXPECT_EQ(none.code, kExitFailed);
    EXPECT_NE(none.err.find("no calibrated model"), std::string::npos) << none.err;
    EXPECT_NE(none.err.find("optimum.json"), std::string::npos) << none.err;
    EXPECT_FALSE(fs::exists(study / "diagnosis" / "gap_map.json"));
    // A broken calibrated model is refused naming its file, and writes nothing.
    fs::create_directories(study / "calibration");
    writeFileAtomically(study / "calibration" / "optimum.json", "{\"name\": \"x\", \"values\": {\"bond_");
    const Outcome broken = run({"diagnose", study.string()});
    EXPECT_EQ(broken.code, kExitFailed);
    EXPECT_NE(broken.err.find("optimum.json"), std::string::npos) << broken.err;
    EXPECT_FALSE(fs::exists(study / "diagnosis" / "gap_map.json"));
    const std::string params = std::string(PETIOLAB_SOURCE_DIR) + "/resources/presets/study-calibrated.json";
    const Outcome phase = run({"diagnose", study.string(), "--params", params, "--phases", "slope,elbow"});
    EXPECT_EQ(phase.code, kExitFailed);
    EXPECT_NE(phase.err.find("elbow"), std::string::npos) << phase.err;
    const Outcome effect = run({"diagnose", study.string(), "--params", params, "--effects", "rate,moonlight"});
    EXPECT_EQ(effect.code, kExitFailed);
    EXPECT_NE(effect.err.find("moonlight"), std::string::npos) << effect.err;
    EXPECT_NE(effect.err.find("shell_core"), std::string::npos) << effect.err;  // the ones it has
    for (const auto& bad : std::vector<std::vector<std::string>>{{"--fdr", "1.5"},
                                                                  {"--fdr", "0"},
                                                                  {"--replicates", "0"},
                                                                  {"--radius-mm", "-2"},
                                                                  {"--refit", "0"},
                                                                  {"--bootstrap", "-1"}}) {
        std::vector<std::string> args = {"diagnose", study.string(), "--params", params};
        args.insert(args.end(), bad.begin(), bad.end());
        const Outcome o = run(args);
        EXPECT_EQ(o.code, kExitUsage) << bad[0] << " " << bad[1] << "\n" << o.err;
        EXPECT_NE(o.err.find(bad[0]), std::string::npos) << o.err;
    }
    fs::remove_all(study);
}
