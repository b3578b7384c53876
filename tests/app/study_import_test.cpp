// Study import from a lab's specimen table and study check (issue 2).
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/workflow/StudyChecker.h"
#include "app/workflow/StudyImporter.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/StudyIO.h"

using namespace petiolab;
using namespace petiolab::app;
namespace fs = std::filesystem;

namespace {

fs::path labFolder(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("petiolab_import_" + name);
    fs::remove_all(d);
    fs::create_directories(d / "raw");
    writeFileAtomically(d / "raw" / "t1.csv", "Angle (°),Torque (N·mm)\n0,0\n1,0.1\n2,0.2\n");
    writeFileAtomically(d / "raw" / "t2.csv", "Angle (°);Torque (N·mm)\n0;0\n-1;-0,1\n-2;-0,2\n");
    writeFileAtomically(d / "raw" / "b1.csv", "Deflection (mm),Force (N)\n0,0\n1,2\n2,3\n");
    return d;
}

}  // namespace

TEST(StudyImport, BuildsStudyFromTable) {
    const fs::path d = labFolder("ok");
    writeFileAtomically(d / "specimens.csv",
                        "id,part,moisture_group,moisture_pct,direction,length_mm,span_mm,grip_mm,test,speed,speed_unit,curve_file,operator\n"
                        "P1,tip,I,60.5,right,70,,12.5,torsion,360,°/min,raw/t1.csv,Li\n"
                        "P2,end,III,,left,70,,,torsion,360,deg/min,raw/t2.csv,\n"
                        "P1,tip,I,60.5,,70,50,,bending,5,mm/s,raw/b1.csv,Li\n");
    const auto r = importStudyTable({d / "specimens.csv", d / "study", "", false});
    ASSERT_EQ(r.study.specimens.size(), 2u);
    ASSERT_EQ(r.study.tests.size(), 3u);
    const Study back = loadStudy(d / "study");
    EXPECT_EQ(back.specimens[0].notes, "operator=Li");
    EXPECT_EQ(back.specimens[0].direction, TwistDirection::Right);
    EXPECT_FALSE(back.specimens[1].moisturePct.has_value());
    // 360°/min = 2π/60 rad/s; 5 mm/s = 0.005 m/s
    EXPECT_NEAR(*back.tests[0].rateSi, 2 * 3.14159265358979323846 / 60.0, 1e-12);
    EXPECT_NEAR(*back.tests[2].rateSi, 0.005, 1e-15);
    EXPECT_NEAR(*back.tests[2].span_m, 0.050, 1e-15);
    EXPECT_NEAR(*back.tests[0].grip_m, 0.0125, 1e-15);
    EXPECT_FALSE(back.tests[1].grip_m.has_value());
    EXPECT_EQ(back.tests[2].curve.size(), 3u);
    EXPECT_TRUE(fs::exists(d / "study" / "curves" / "b1.csv"));
    const auto check = checkStudy(d / "study");
    EXPECT_EQ(check.errorCount(), 0);
    // P2's torsion test has no grip_mm (P1's has one; bending has no clamps):
    // one line says how many, and what the model does instead.
    int gripLines = 0;
    for (const auto& issue : check.problems)
        if (issue.message.find("1 tension/torsion test(s) without grip_mm") != std::string::npos) ++gripLines;
    EXPECT_EQ(gripLines, 1);
    fs::remove_all(d);
}

TEST(StudyImport, GripsThatHoldTheWholeSpecimenAreAnError) {
    const fs::path d = labFolder("grips");
    writeFileAtomically(d / "specimens.csv",
                        "id,part,direction,length_mm,grip_mm,test,speed,speed_unit,curve_file\n"
                        "P1,tip,right,70,35,torsion,360,°/min,raw/t1.csv\n");
    importStudyTable({d / "specimens.csv", d / "study", "", false});
    const auto check = checkStudy(d / "study");
    EXPECT_EQ(check.errorCount(), 1);
    bool named = false;
    for (const auto& issue : check.problems)
        named = named || issue.message.find("grip_mm 35 at each end leaves no free length on the 70 mm specimen") != std::string::npos;
    EXPECT_TRUE(named);
    writeFileAtomically(d / "negative.csv", "id,length_mm,grip_mm,test,curve_file\nP1,70,-2,tension,raw/b1.csv\n");
    try {
        importStudyTable({d / "negative.csv", d / "study2", "", false});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("positive length"), std::string::npos) << e.what();
        EXPECT_EQ(e.where().line, 2);
    }
    fs::remove_all(d);
}

TEST(StudyImport, BadCellNamesLineAndColumn) {
    const fs::path d = labFolder("bad");
    writeFileAtomically(d / "specimens.csv",
                        "id,part,test,speed,speed_unit,curve_file,length_mm\n"
                        "P1,tip,torsion,360,°/min,raw/t1.csv,70\n"
                        "P2,tip,shear-box,1,mm/s,raw/b1.csv,70\n");
    try {
        importStudyTable({d / "specimens.csv", d / "study", "", false});
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.where().line, 3);
        EXPECT_EQ(e.where().column, 3);
        EXPECT_NE(std::string(e.what()).find("shear-box"), std::string::npos);
    }
    EXPECT_FALSE(fs::exists(d / "study" / "study.json"));
    writeFileAtomically(d / "specimens2.csv", "id,test,speed,speed_unit,curve_file\nP1,torsion,5,mm/s,raw/t1.csv\n");
    try {
        importStudyTable({d / "specimens2.csv", d / "study", "", false});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("angular velocity"), std::string::npos) << e.what();
    }
    fs::remove_all(d);
}

TEST(StudyImport, RefusesToOverwriteExistingStudy) {
    const fs::path d = labFolder("exists");
    writeFileAtomically(d / "specimens.csv", "id,test,curve_file,length_mm\nP1,torsion,raw/t1.csv,70\n");
    importStudyTable({d / "specimens.csv", d / "study", "first", false});
    const std::string before = readFile(d / "study" / "study.json");
    EXPECT_THROW(importStudyTable({d / "specimens.csv", d / "study", "second", false}), Error);
    EXPECT_EQ(readFile(d / "study" / "study.json"), before);
    fs::remove_all(d);
}

TEST(StudyCheck, ListsEveryProblem) {
    const fs::path d = labFolder("check");
    writeFileAtomically(d / "specimens.csv",
                        "id,part,test,curve_file,length_mm\nP1,tip,torsion,raw/t1.csv,70\nP2,end,torsion,raw/t2.csv,70\n");
    importStudyTable({d / "specimens.csv", d / "study", "", false});
    // The import refuses torsion tests without a length (issue 16); a study
    // edited by hand can still lack one, and the check must say so.
    {
        nlohmann::json j = nlohmann::json::parse(readFile(d / "study" / "study.json"));
        for (auto& sp : j["specimens"]) sp.erase("length_mm");
        writeFileAtomically(d / "study" / "study.json", j.dump(2));
    }
    // Break one curve after import, so the check has two kinds of error.
    writeFileAtomically(d / "study" / "curves" / "t2.csv", "Angle (°),Torque (N·mm)\n0,0\n1,x\n2,2\n");
    const auto report = checkStudy(d / "study");
    // P1 and P2: no length (2 errors), t2.csv broken (1 error)
    EXPECT_EQ(report.errorCount(), 3);
    bool sawLine = false;
    for (const auto& p : report.problems) sawLine = sawLine || p.message.find("t2.csv:3:2") != std::string::npos;
    EXPECT_TRUE(sawLine);
    EXPECT_GE(report.warningCount(), 2);  // no moisture group, no speed ...
    fs::remove_all(d);
}
