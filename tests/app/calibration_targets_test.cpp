// Measured calibration targets from the bundled sample study, checked against
// the generator's ground truth (resources/sample-study/ground_truth.json, the
// noiseless values each synthetic curve was drawn from):
//  - the mean bending peak of the five bending tests and the mean tension
//    stiffness, recovered by the curve analysis within 0.5 % (issue 2's
//    recovery test bounds its worst error at 0.23 %);
//  - each mean's relative standard error, within 25 % of the one computed
//    from the truth's own per-test values (sd / sqrt(n) / mean), and the
//    inverse-variance weights that follow (times the user's ":2");
//  - the virtual test's extent: past the latest measured failure (here, peak);
//  - the model section of the bending specimens: the equal-area circle of the
//    middle part's section image (they have no section record), whose truth
//    area is in ground_truth.json;
//  - the default joint targets: slope, peak and peak position of every kind.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "app/workflow/calibration/CalibrationTargets.h"
#include "core/Error.h"
#include "core/StudyIO.h"

using namespace petiolab;

namespace {

nlohmann::json truth() {
    std::ifstream in(std::string(PETIOLAB_SOURCE_DIR) + "/resources/sample-study/ground_truth.json");
    return nlohmann::json::parse(in);
}

std::vector<double> truthValues(const std::string& kind, const std::string& key) {
    std::vector<double> v;
    const nlohmann::json all = truth();  // a range-for over truth().at(...) would dangle
    for (const auto& t : all.at("tests"))
        if (t.at("kind") == kind) v.push_back(t.at(key).get<double>());
    return v;
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / v.size();
}

double relativeSe(const std::vector<double>& v) {
    const double m = mean(v);
    double ss = 0;
    for (double x : v) ss += (x - m) * (x - m);
    return std::sqrt(ss / (v.size() - 1)) / std::sqrt(static_cast<double>(v.size())) / m;
}

}  // namespace

TEST(CalibrationTargets, MeasuredValuesErrorsWeightsExtentAndSectionFromTheSampleStudy) {
    const Study study = loadStudy(std::string(PETIOLAB_SOURCE_DIR) + "/resources/sample-study", true);
    NullFeedback fb;
    const app::StudyAnalysisResult analysis = app::analyseStudy(study, {}, fb);
    const auto ts =
        app::measuredTargets(study, analysis, {"bending.peak_force_N:2", "tension.stiffness_N_per_mm"}, {});
    ASSERT_EQ(ts.size(), 2u);
    const auto peaks = truthValues("bending", "peak_force_N");
    const auto stiff = truthValues("tension", "stiffness_N_per_mm");
    EXPECT_NEAR(ts[0].measured / mean(peaks), 1.0, 0.005);
    EXPECT_NEAR(ts[1].measured / mean(stiff), 1.0, 0.005);
    EXPECT_EQ(ts[0].replicates, 5);
    EXPECT_NEAR(ts[0].relativeStandardError / relativeSe(peaks), 1.0, 0.25);
    EXPECT_NEAR(ts[1].relativeStandardError / relativeSe(stiff), 1.0, 0.25);
    // w = user weight / rse^2, normalised to a mean of 1.
    const double ratio = ts[0].weight / ts[1].weight;
    EXPECT_NEAR(ratio, 2.0 * std::pow(ts[1].relativeStandardError / ts[0].relativeStandardError, 2), 1e-9);
    EXPECT_NEAR(0.5 * (ts[0].weight + ts[1].weight), 1.0, 1e-12);
    // The bending test runs past the latest measured peak (these curves soften
    // plastically instead of breaking, so the peak is where they fail).
    double latest = 0;
    for (double f : truthValues("bending", "displacement_at_peak_mm")) latest = std::max(latest, f);
    EXPECT_GT(ts[0].request.protocol.endDisplacement * 1e3, latest);
    // The middle part's section image: equal-area circle of its truth area.
    double area = 0;
    const nlohmann::json all = truth();
    for (const auto& im : all.at("images"))
        if (im.at("part") == "middle") area = im.at("area_mm2").get<double>();
    EXPECT_NEAR(ts[0].request.specimen.radius_m * 1e3 / std::sqrt(area / std::numbers::pi), 1.0, 0.02);
    EXPECT_NE(ts[0].request.specimen.radiusKind.find("section image of part middle"), std::string::npos)
        << ts[0].request.specimen.radiusKind;

    const auto specs = app::defaultTargetSpecs(analysis);
    for (const char* s : {"tension.slope_N_per_mm", "tension.peak_force_N", "bending.slope_N_per_mm",
                          "bending.peak_force_N", "torsion.slope_Nmm_per_rad", "torsion.peak_torque_Nmm",
                          "torsion.angle_at_peak_deg"})
        EXPECT_NE(std::find(specs.begin(), specs.end(), s), specs.end()) << s;

    EXPECT_THROW(app::measuredTargets(study, analysis, {"bending.peak_force_N:heavy"}, {}), Error);
    EXPECT_THROW(app::measuredTargets(study, analysis, {"bending.peak_force_N:-1"}, {}), Error);
}
