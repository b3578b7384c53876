// A feature a simulated run does not report (e.g. a curve the lab analysis
// cannot read, as a torsion curve that breaks within its first samples):
// in validation the row says so (simulated NaN, a note) and the rest of the
// validation stands; as a calibration target it is an error that names the
// feature and what the run does report. The stand-in reports only
// peak_force_N (CalibStandIn.h), so "stiffness_N_per_mm" is missing by
// construction; its tension peak at the base point is 6 (hand-worked there).
#include <gtest/gtest.h>

#include <cmath>

#include "CalibStandIn.h"
#include "core/Error.h"
#include "fitting/calibration/Validation.h"

using namespace petiolab;
using namespace petiolab::fitting;

TEST(CalibMissingFeature, ValidationRowSaysSoAndTheOthersStand) {
    calibtest::StandInSimulator sim(0.0);
    RunPool pool(sim, {1, 1, std::nullopt});
    CalibrationTarget peak = calibtest::target("tension", 6.5);
    CalibrationTarget stiffness = peak;
    stiffness.feature = "stiffness_N_per_mm";
    stiffness.measured = 4.0;
    NullFeedback fb;
    const ValidationResult v = validate(pool, calibtest::baseParameters(), {peak, stiffness}, "coarse", 1, 1, fb);
    ASSERT_EQ(v.rows.size(), 2u);
    EXPECT_NEAR(v.rows[0].simulated, 6.0, 1e-12);
    EXPECT_NEAR(v.rows[0].relativeErrorPercent, 0.5 / 6.5 * 100.0, 1e-9);
    EXPECT_TRUE(v.rows[0].note.empty());
    EXPECT_TRUE(std::isnan(v.rows[1].simulated));
    EXPECT_TRUE(std::isnan(v.rows[1].relativeErrorPercent));
    EXPECT_NE(v.rows[1].note.find("stiffness_N_per_mm"), std::string::npos);
    EXPECT_TRUE(v.toJson()[1].contains("note"));
}

TEST(CalibMissingFeature, AsACalibrationTargetItIsANamedError) {
    calibtest::StandInSimulator sim(0.0);
    RunPool pool(sim, {1, 1, std::nullopt});
    CalibrationTarget stiffness = calibtest::target("bending", 2.0);
    stiffness.feature = "stiffness_N_per_mm";
    NullFeedback fb;
    try {
        runAt(pool, calibtest::baseParameters(), {stiffness}, "coarse", 1, 1, 4, fb);
        FAIL() << "a missing target feature was accepted";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("stiffness_N_per_mm"), std::string::npos);
        EXPECT_NE(e.message().find("peak_force_N"), std::string::npos);  // what the run does report
    }
}
