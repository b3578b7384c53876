// Mistyped section results in study.json (issue 16): a K_mm4 of "x" or -1, or
// a `sections` that is an array, must fail `study check` naming the JSON path,
// and `study analyse` must refuse the study instead of silently using another
// K (it reported G = 4.31 instead of 1.12 MPa). A run that could analyse none
// of its tests exits non-zero and leaves the results folder as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/CliContext.h"
#include "app/cli/CliFeedback.h"
#include "app/cli/StudyCommand.h"
#include "app/workflow/StudyChecker.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonReader.h"

using namespace petiolab;
using namespace petiolab::app;
namespace fs = std::filesystem;

namespace {

// A copy of the bundled sample study whose study.json is edited by `edit`.
fs::path editedStudy(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    const fs::path d = fs::path(PETIOLAB_BINARY_DIR) / "test-tmp" / "app" / ("results-" + name);
    fs::remove_all(d);
    fs::create_directories(d.parent_path());
    fs::copy(fs::path(PETIOLAB_SOURCE_DIR) / "resources" / "sample-study", d, fs::copy_options::recursive);
    nlohmann::json j = parseJsonText(readFile(d / "study.json"), "study.json");
    edit(j);
    writeFileAtomically(d / "study.json", j.dump(2));
    return d;
}

std::string firstError(const StudyCheckReport& r) {
    for (const auto& p : r.problems)
        if (p.severity == StudyProblem::Severity::Error) return p.where + " " + p.message;
    return "";
}

// Runs `petiolab study ...` in process; returns the error message ("" = success).
std::string runStudy(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    CliFeedback feedback(err, true);
    CliContext ctx{out, err, feedback};
    CLI::App app{"petiolab"};
    app.require_subcommand(1);
    addStudyCommand(app, ctx);
    std::vector<const char*> argv{"petiolab", "study"};
    for (const auto& a : args) argv.push_back(a.c_str());
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

const char* kSpecimen = "tip-I-L-1";

}  // namespace

TEST(StudyResultsCheck, MistypedKFailsCheckAndAnalyse) {
    const fs::path d = editedStudy("k-string", [](nlohmann::json& j) { j["results"]["sections"][kSpecimen]["K_mm4"] = "x"; });
    const std::string e = firstError(checkStudy(d));
    EXPECT_NE(e.find("results.sections.tip-I-L-1.K_mm4"), std::string::npos) << e;
    EXPECT_NE(e.find("expected a number, found the string \"x\""), std::string::npos) << e;
    const std::string a = runStudy({"analyse", d.string()});
    EXPECT_NE(a.find("K_mm4"), std::string::npos) << a;
    EXPECT_FALSE(fs::exists(d / "analysis" / "summary.txt"));
}

TEST(StudyResultsCheck, NegativeKFailsCheck) {
    const fs::path d = editedStudy("k-negative", [](nlohmann::json& j) { j["results"]["sections"][kSpecimen]["K_mm4"] = -1; });
    const std::string e = firstError(checkStudy(d));
    EXPECT_NE(e.find("results.sections.tip-I-L-1.K_mm4: must be positive"), std::string::npos) << e;
}

TEST(StudyResultsCheck, SectionsMustBeAnObjectOfObjects) {
    const fs::path a = editedStudy("sections-array", [](nlohmann::json& j) { j["results"]["sections"] = {1, 2}; });
    EXPECT_NE(firstError(checkStudy(a)).find("results.sections: expected an object"), std::string::npos)
        << firstError(checkStudy(a));
    const fs::path b = editedStudy("section-number", [](nlohmann::json& j) { j["results"]["sections"][kSpecimen] = 3; });
    EXPECT_NE(firstError(checkStudy(b)).find("results.sections.tip-I-L-1: expected an object"), std::string::npos)
        << firstError(checkStudy(b));
}

TEST(StudyResultsCheck, WellTypedResultsPass) {
    const fs::path d = editedStudy("k-ok", [](nlohmann::json& j) { j["results"]["sections"][kSpecimen]["K_mm4"] = 48.7; });
    EXPECT_EQ(checkStudy(d).errorCount(), 0) << firstError(checkStudy(d));
}

TEST(StudyResultsCheck, AnalysingNothingIsAnError) {
    // Every test without a curve file: nothing can be analysed.
    const fs::path d = editedStudy("no-curves", [](nlohmann::json& j) {
        for (auto& t : j["tests"]) t.erase("curve_file");
        j.erase("images");
    });
    const std::string e = runStudy({"analyse", d.string()});
    EXPECT_NE(e.find("none of the 100 tests could be analysed"), std::string::npos) << e;
    EXPECT_FALSE(fs::exists(d / "analysis"));
    const fs::path empty = editedStudy("no-tests", [](nlohmann::json& j) { j["tests"] = nlohmann::json::array(); });
    EXPECT_NE(runStudy({"analyse", empty.string()}).find("no tests"), std::string::npos);
}
