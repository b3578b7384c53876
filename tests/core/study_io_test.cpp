#include <gtest/gtest.h>

#include <filesystem>

#include "core/AtomicFile.h"
#include "core/CurveCsv.h"
#include "core/Error.h"
#include "core/StudyIO.h"

using namespace petiolab;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("petiolab_" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

Study smallStudy(const fs::path& folder) {
    Study s;
    s.title = "round trip";
    s.folder = folder;
    Specimen sp;
    sp.id = "S1";
    sp.part = "tip";
    sp.moistureGroup = "II";
    sp.moisturePct = 70.5;
    sp.direction = TwistDirection::Left;
    sp.length_m = 0.070;
    s.specimens.push_back(sp);
    TestRecord t;
    t.id = "T1";
    t.specimenId = "S1";
    t.kind = TestKind::Torsion;
    t.curveFile = "curves/T1.csv";
    t.rateSi = 360.0 * 3.14159265358979323846 / 180.0 / 60.0;
    t.grip_m = 0.0125;
    s.tests.push_back(t);
    ParameterSet p;
    p.name = "study";
    p.values["bond_normal_stiffness_N_per_m3"] = 2e9;
    s.parameterSets.push_back(p);
    s.results["note"] = "kept";
    Curve c;
    c.xAxis = {"angle", Dimension::Angle, "°"};
    c.yAxis = {"torque", Dimension::Torque, "N·mm"};
    c.x = {0, 0.1, 0.2};
    c.y = {0, 1e-3, 2e-3};
    writeCurveCsv(folder / t.curveFile, c);
    return s;
}

}  // namespace

TEST(StudyIO, SaveAndLoadRoundTrip) {
    const fs::path dir = freshDir("study_rt");
    saveStudy(smallStudy(dir));
    const Study back = loadStudy(dir);
    ASSERT_EQ(back.specimens.size(), 1u);
    EXPECT_EQ(back.specimens[0].part, "tip");
    EXPECT_DOUBLE_EQ(*back.specimens[0].moisturePct, 70.5);
    EXPECT_NEAR(*back.specimens[0].length_m, 0.070, 1e-15);
    EXPECT_EQ(back.specimens[0].direction, TwistDirection::Left);
    ASSERT_EQ(back.tests.size(), 1u);
    EXPECT_NEAR(*back.tests[0].rateSi, 2.0 * 3.14159265358979323846 / 60.0, 1e-12);  // 360°/min = 2π/60 rad/s
    EXPECT_EQ(back.tests[0].curve.size(), 3u);
    EXPECT_NEAR(*back.tests[0].grip_m, 0.0125, 1e-15);  // written as grip_mm 12.5
    EXPECT_DOUBLE_EQ(back.parameterSets[0].get("bond_normal_stiffness_N_per_m3"), 2e9);
    EXPECT_EQ(back.results["note"], "kept");
    fs::remove_all(dir);
}

// A name that is not UTF-8 (a Latin-1 "é" as a file name on the disk could
// bring one) cannot go into JSON: the save is refused with an Error naming
// study.json, and the study saved before stays as it was.
TEST(StudyIO, TextThatIsNotUtf8IsRefusedAndTheEarlierSaveKept) {
    const fs::path dir = freshDir("study_latin1");
    Study s = smallStudy(dir);
    saveStudy(s);
    const std::string before = readFile(dir / "study.json");
    s.specimens[0].part = "p\xE9tiole";
    try {
        saveStudy(s);
        FAIL() << "saved text that is not UTF-8";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not UTF-8"), std::string::npos) << e.what();
        EXPECT_NE(e.where().file.find("study.json"), std::string::npos);
    }
    EXPECT_EQ(readFile(dir / "study.json"), before);
    fs::remove_all(dir);
}

TEST(StudyIO, NewerSchemaIsRefusedAndFileUntouched) {
    const fs::path dir = freshDir("study_newer");
    const std::string text = R"({"schema_version": 99, "title": "future"})";
    writeFileAtomically(dir / "study.json", text);
    try {
        loadStudy(dir);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("newer PetioLab"), std::string::npos);
    }
    EXPECT_EQ(readFile(dir / "study.json"), text);
    fs::remove_all(dir);
}

TEST(StudyIO, SyntaxErrorNamesLineAndColumn) {
    const fs::path dir = freshDir("study_syntax");
    writeFileAtomically(dir / "study.json", "{\n  \"schema_version\": 1,\n  \"title\": oops\n}\n");
    try {
        loadStudy(dir);
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.where().line, 3);
        EXPECT_GT(e.where().column, 1);
    }
    fs::remove_all(dir);
}

TEST(StudyIO, SemanticErrorsNameTheJsonPath) {
    const nlohmann::json j = nlohmann::json::parse(R"({"schema_version":1,
        "specimens":[{"id":"A"}],
        "tests":[{"id":"t","specimen":"A","kind":"torsion"},{"id":"u","specimen":"B","kind":"torsion"}]})");
    try {
        studyFromJson(j, "study.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("tests[1].specimen"), std::string::npos) << e.what();
    }
    const nlohmann::json k = nlohmann::json::parse(R"({"schema_version":1,"specimens":[{"id":"A","length_mm":"70"}]})");
    EXPECT_THROW(studyFromJson(k, "study.json"), Error);
    const nlohmann::json kind = nlohmann::json::parse(R"({"schema_version":1,"specimens":[{"id":"A"}],
        "tests":[{"id":"t","specimen":"A","kind":"shear-box"}]})");
    try {
        studyFromJson(kind, "study.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("tests[0].kind"), std::string::npos) << e.what();
    }
    const nlohmann::json grip = nlohmann::json::parse(R"({"schema_version":1,"specimens":[{"id":"A"}],
        "tests":[{"id":"t","specimen":"A","kind":"tension","grip_mm":0}]})");
    try {
        studyFromJson(grip, "study.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("tests[0].grip_mm"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("positive length"), std::string::npos) << e.what();
    }
}

TEST(AtomicFile, FailedWriteLeavesEarlierContent) {
    const fs::path dir = freshDir("atomic");
    writeFileAtomically(dir / "a.txt", "first");
    // A folder where the file should go makes the rename fail; the old file
    // (elsewhere) and the folder are untouched, and no temp file is left.
    fs::create_directories(dir / "blocked");
    fs::create_directories(dir / "blocked" / "inside");
    EXPECT_THROW(writeFileAtomically(dir / "blocked", "second"), Error);
    EXPECT_EQ(readFile(dir / "a.txt"), "first");
    int leftovers = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp") != std::string::npos) ++leftovers;
    EXPECT_EQ(leftovers, 0);
    writeFileAtomically(dir / "a.txt", "second");
    EXPECT_EQ(readFile(dir / "a.txt"), "second");
    fs::remove_all(dir);
}
