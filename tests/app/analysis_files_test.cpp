// The files of `study analyse` (issue 16): anova.json holds the same ANOVA
// tables as analysis.json and summary.txt. It used to be [] always, because it
// iterated over a reference into a destroyed temporary; the tables here are
// written by hand, so the test does not depend on the ANOVA code.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/workflow/AnalysisTables.h"
#include "app/workflow/StudyAnalysis.h"
#include "core/AtomicFile.h"
#include "core/JsonReader.h"

using namespace petiolab;
using namespace petiolab::app;
namespace fs = std::filesystem;

namespace {

fs::path tempFolder(const std::string& name) {
    const fs::path d = fs::path(PETIOLAB_BINARY_DIR) / "test-tmp" / "app" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

nlohmann::json readJson(const fs::path& f) { return parseJsonText(readFile(f), f.string()); }

TEST(AnalysisFiles, AnovaJsonHoldsEveryTable) {
    StudyAnalysisResult r;
    AnovaReport g;
    g.quantity = "G_MPa";
    g.design = "part × moisture_group (torsion)";
    g.table = {{"method", "Type III"},
               {"rows", nlohmann::json::array({{{"source", "part"}, {"SS", 1.5}, {"df", 2}, {"F", 7.25}, {"p", 0.004}},
                                               {{"source", "Residual"}, {"SS", 0.75}, {"df", 9}}})}};
    AnovaReport t;
    t.quantity = "peak_torque_Nmm";
    t.design = "part × moisture_group (torsion)";
    t.error = "an empty cell: end × III";
    r.anovas = {g, t};

    const fs::path out = tempFolder("anova-json");
    writeStudyAnalysis(r, out);
    const nlohmann::json anova = readJson(out / "anova.json");
    ASSERT_TRUE(anova.is_array());
    ASSERT_EQ(anova.size(), 2u);
    EXPECT_EQ(anova[0].at("quantity"), "G_MPa");
    EXPECT_EQ(anova[0].at("table"), g.table);
    EXPECT_EQ(anova[1].at("quantity"), "peak_torque_Nmm");
    EXPECT_EQ(anova[1].at("error"), "an empty cell: end × III");
    EXPECT_EQ(anova, readJson(out / "analysis.json").at("anova"));
}

}  // namespace
