// Measured calibration targets from the bundled sample study, checked against
// the generator's ground truth (resources/sample-study/ground_truth.json, the
// noiseless values each synthetic curve was drawn from): the mean bending peak
// of the five bending tests (7.3496 N) and the mean tension stiffness
// (4.1479 N/mm). The curve analysis recovers them within 0.5 % (issue 2's
// recovery test bounds its worst error at 0.23 %). Also: the weight suffix of
// a joint target, the extent of the virtual test (to the measured peak), and
// the equal-area circle of the study's section records.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "app/workflow/calibration/CalibrationWorkflow.h"
#include "core/Error.h"
#include "core/StudyIO.h"

using namespace petiolab;

namespace {

double meanTruth(const std::string& kind, const std::string& key) {
    std::ifstream in(std::string(PETIOLAB_SOURCE_DIR) + "/resources/sample-study/ground_truth.json");
    const auto j = nlohmann::json::parse(in);
    double sum = 0;
    int n = 0;
    for (const auto& t : j.at("tests"))
        if (t.at("kind") == kind) {
            sum += t.at(key).get<double>();
            ++n;
        }
    return sum / n;
}

}  // namespace

TEST(CalibrationTargets, MeasuredValuesWeightsExtentAndRadiusFromTheSampleStudy) {
    const Study study = loadStudy(std::string(PETIOLAB_SOURCE_DIR) + "/resources/sample-study", true);
    app::CalibrationWorkflowOptions o;
    NullFeedback fb;
    const auto ts = app::measuredTargets(study, {"bending.peak_force_N:2", "tension.stiffness_N_per_mm"}, o, fb);
    ASSERT_EQ(ts.size(), 2u);
    EXPECT_NEAR(ts[0].measured / meanTruth("bending", "peak_force_N"), 1.0, 0.005);
    EXPECT_DOUBLE_EQ(ts[0].weight, 2.0);
    EXPECT_NEAR(ts[1].measured / meanTruth("tension", "stiffness_N_per_mm"), 1.0, 0.005);
    EXPECT_DOUBLE_EQ(ts[1].weight, 1.0);
    // The bending test runs to the mean measured deflection at the peak.
    EXPECT_NEAR(ts[0].request.protocol.endDisplacement * 1e3 / meanTruth("bending", "displacement_at_peak_mm"), 1.0,
                0.01);
    // Equal-area circle of the mean U x t of the study's section records.
    const auto& secs = study.results.at("sections");
    double area = 0;
    for (const auto& [id, r] : secs.items()) area += r.at("U_mm").get<double>() * r.at("t_mm").get<double>();
    const double r = std::sqrt(area / static_cast<double>(secs.size()) / std::numbers::pi) * 1e-3;
    EXPECT_NEAR(ts[0].request.specimen.radius_m, r, 1e-12);

    EXPECT_THROW(app::measuredTargets(study, {"bending.peak_force_N:heavy"}, o, fb), Error);
    EXPECT_THROW(app::measuredTargets(study, {"bending.peak_force_N:-1"}, o, fb), Error);
}
