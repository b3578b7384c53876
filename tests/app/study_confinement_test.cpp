// A study is confined to its folder (issue 16): a curve_file of
// ../../../../etc/passwd or /etc/passwd was followed, and the error printed
// the first lines of /etc/passwd; an image path to /etc/shadow passed
// `study check`. Paths in study.json must be relative and resolve, symlinks
// included, inside the study; `study import` copies files in, so its table
// may point anywhere, but the study it writes may not.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/CliContext.h"
#include "app/cli/CliFeedback.h"
#include "app/cli/CliMain.h"
#include "app/workflow/StudyChecker.h"
#include "app/workflow/StudyImporter.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonReader.h"
#include "core/StudyIO.h"

using namespace petiolab;
using namespace petiolab::app;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = fs::path(PETIOLAB_BINARY_DIR) / "test-tmp" / "app" / "confinement";

// A one-test study whose curve_file and image file are given.
fs::path study(const std::string& name, const std::string& curveFile, const std::string& imageFile = "") {
    const fs::path d = kRoot / name;
    fs::remove_all(d);
    fs::create_directories(d / "curves");
    writeFileAtomically(d / "curves" / "t1.csv", "Angle (°),Torque (N·mm)\n0,0\n1,0.1\n2,0.2\n");
    nlohmann::json j = {{"schema_version", 1},
                        {"specimens", {{{"id", "P1"}, {"part", "tip"}, {"length_mm", 70}}}},
                        {"tests", {{{"id", "T1"}, {"specimen", "P1"}, {"kind", "torsion"}, {"curve_file", curveFile}}}}};
    if (!imageFile.empty()) j["images"] = {{{"id", "I1"}, {"specimen", "P1"}, {"file", imageFile}}};
    writeFileAtomically(d / "study.json", j.dump(2));
    return d;
}

std::string checkErrors(const fs::path& d) {
    std::string all;
    for (const auto& p : checkStudy(d).problems)
        if (p.severity == StudyProblem::Severity::Error) all += p.where + " " + p.message + "\n";
    return all;
}

std::pair<int, std::string> cli(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    CliFeedback feedback(err, true);
    CliContext ctx{out, err, feedback};
    std::vector<const char*> argv{"petiolab"};
    for (const auto& a : args) argv.push_back(a.c_str());
    const int code = runCli(static_cast<int>(argv.size()), argv.data(), ctx);
    return {code, out.str() + err.str()};
}

// Nothing of the outside file may appear in any message.
void expectNoLeak(const std::string& text) {
    EXPECT_EQ(text.find("root:"), std::string::npos) << text;
    EXPECT_EQ(text.find("SECRET"), std::string::npos) << text;
}

fs::path outsideFile() {
    fs::create_directories(kRoot);
    const fs::path f = kRoot / "outside-secret.csv";
    writeFileAtomically(f, "SECRET-HEADER,SECRET-2\nSECRET,1\n");
    return f;
}

}  // namespace

TEST(StudyConfinement, ClimbingAndAbsolutePathsAreRefused) {
    for (const std::string& p : {std::string("../../../../etc/passwd"), std::string("/etc/passwd"),
                                 std::string("curves/../../x.csv")}) {
        const fs::path d = study("climb", p);
        const std::string e = checkErrors(d);
        EXPECT_NE(e.find("tests[0].curve_file"), std::string::npos) << p << ": " << e;
        EXPECT_TRUE(e.find("leaves the study folder") != std::string::npos ||
                    e.find("must be relative") != std::string::npos)
            << e;
        expectNoLeak(e);
        const auto [code, text] = cli({"study", "analyse", d.string()});
        EXPECT_EQ(code, kExitFailed) << text;
        expectNoLeak(text);
    }
    const fs::path ok = study("normal", "./curves/../curves/t1.csv");
    EXPECT_EQ(checkErrors(ok), "");
}

TEST(StudyConfinement, SymlinksOutOfTheStudyAreRefused) {
    const fs::path secret = outsideFile();
    const fs::path d = study("link-file", "curves/evil.csv");
    fs::create_symlink(secret, d / "curves" / "evil.csv");
    std::string e = checkErrors(d);
    EXPECT_NE(e.find("resolves outside the study folder"), std::string::npos) << e;
    expectNoLeak(e);
    const auto [code, text] = cli({"study", "analyse", d.string()});
    EXPECT_EQ(code, kExitFailed);
    expectNoLeak(text);
    // A linked folder: curves -> a folder outside.
    const fs::path e2 = study("link-folder", "data/outside-secret.csv");
    fs::create_directory_symlink(kRoot, e2 / "data");
    e = checkErrors(e2);
    EXPECT_NE(e.find("resolves outside"), std::string::npos) << e;
    expectNoLeak(e);
    // A link that stays inside the study is fine.
    const fs::path in = study("link-inside", "curves/alias.csv");
    fs::create_symlink(in / "curves" / "t1.csv", in / "curves" / "alias.csv");
    EXPECT_EQ(checkErrors(in), "");
}

TEST(StudyConfinement, ImagePathsAreConfinedToo) {
    const fs::path d = study("image", "curves/t1.csv", "/etc/shadow");
    const std::string e = checkErrors(d);
    EXPECT_NE(e.find("images[0].file"), std::string::npos) << e;
    EXPECT_NE(e.find("must be relative"), std::string::npos) << e;
    const fs::path f = study("image-dir", "curves/t1.csv", "curves");
    EXPECT_NE(checkErrors(f).find("not a regular file"), std::string::npos) << checkErrors(f);
}

TEST(StudyConfinement, ImportCopiesOutsideFilesIn) {
    const fs::path lab = kRoot / "lab";
    fs::remove_all(lab);
    fs::create_directories(lab / "a");
    fs::create_directories(lab / "b");
    writeFileAtomically(lab / "a" / "t.csv", "Angle (°),Torque (N·mm)\n0,0\n1,0.1\n2,0.2\n");
    writeFileAtomically(lab / "b" / "t.csv", "Angle (°),Torque (N·mm)\n0,0\n1,0.3\n2,0.6\n");
    // Absolute and climbing paths in the table are fine: they are copied in.
    writeFileAtomically(lab / "a" / "table.csv", "id,length_mm,test,curve_file\nP1,70,torsion," +
                                                     (lab / "a" / "t.csv").string() + "\nP2,70,torsion,../b/t.csv\n");
    const fs::path out = kRoot / "imported";
    fs::remove_all(out);
    importStudyTable({lab / "a" / "table.csv", out, "", false});
    const Study s = loadStudy(out);
    ASSERT_EQ(s.tests.size(), 2u);
    EXPECT_EQ(s.tests[0].curveFile, "curves/t.csv");
    EXPECT_EQ(s.tests[1].curveFile, "curves/t-2.csv");  // same name, another file: not overwritten
    EXPECT_NEAR(s.tests[1].curve.y[2], 0.6e-3, 1e-12);  // N·mm → N·m
    EXPECT_EQ(checkErrors(out), "");
}
