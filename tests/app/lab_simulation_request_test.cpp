// assembleRun (issue 15): the one conversion of a lab user's request into the
// solver's SI run, shared by `petiolab simulate` and the Simulation page.
// Expected values are the units' definitions worked by hand (1 ° = π/180 rad,
// 1 min = 60 s), not the unit table under test.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "app/workflow/simulation/LabSimulationRequest.h"
#include "core/Error.h"
#include "core/Feedback.h"
#include "fitting/calibration/LabFeatureSimulator.h"
#include "sim/DemSimulator.h"
#include "sim/ModelParameters.h"

using namespace petiolab;
using namespace petiolab::app;

namespace {

std::string errorOf(const LabSimulationRequest& q) {
    try {
        assembleRun(q);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(LabSimulationRequest, TorsionInDegreesPerMinuteAndDegrees) {
    LabSimulationRequest q;
    q.test = TestKind::Torsion;
    q.speed = 360.0;
    q.end = 90.0;
    q.direction = TwistDirection::Right;
    const AssembledRun a = assembleRun(q);
    EXPECT_DOUBLE_EQ(a.protocol.rateSi, 2.0 * std::numbers::pi / 60.0);  // one turn a minute
    EXPECT_DOUBLE_EQ(a.protocol.endDisplacement, std::numbers::pi / 2.0);
    EXPECT_EQ(a.protocol.direction, TwistDirection::Right);
}

TEST(LabSimulationRequest, OtherSpellingsOfASpeedAreConvertedAndAWrongKindIsRefused) {
    LabSimulationRequest q;
    q.test = TestKind::Tension;
    q.speed = 3.0;
    q.speedUnit = "mm/min";
    EXPECT_DOUBLE_EQ(assembleRun(q).protocol.rateSi, 3e-3 / 60.0);
    q.speedUnit = "°/min";  // an angular speed for a tension test
    EXPECT_NE(errorOf(q).find("loading speed"), std::string::npos);
    q.speedUnit = "furlongs";
    EXPECT_FALSE(errorOf(q).empty());
}

TEST(LabSimulationRequest, LeftOutValuesKeepTheSolversStudyDefaults) {
    LabSimulationRequest q;  // bending, nothing given
    const AssembledRun a = assembleRun(q);
    EXPECT_EQ(a.protocol.rateSi, 0.0);          // the solver's 5 mm/s
    EXPECT_EQ(a.protocol.endDisplacement, 0.0);  // the solver's 8 mm
    EXPECT_DOUBLE_EQ(a.geometry.radius_m, 3.5e-3);
    EXPECT_EQ(a.geometry.radiusKind, "default 3.5 mm");
    EXPECT_DOUBLE_EQ(a.geometry.length_m, 0.070);
    EXPECT_DOUBLE_EQ(a.protocol.span_m, 0.050);
    EXPECT_EQ(a.protocol.direction, TwistDirection::None);
}

TEST(LabSimulationRequest, InconsistentSpecimensAreRefusedBeforeAnyRun) {
    LabSimulationRequest q;
    q.length_mm = 40.0;
    q.span_mm = 40.0;
    EXPECT_NE(errorOf(q).find("span"), std::string::npos);
    q.span_mm = 30.0;
    q.radius_mm = 2.0;
    q.sectionPolygon_m = {{0.0, 0.0}, {1e-3, 0.0}, {0.0, 1e-3}};
    EXPECT_NE(errorOf(q).find("not both"), std::string::npos);
    q.radius_mm = 0.0;
    q.sectionLabel = "u.tif";
    EXPECT_EQ(assembleRun(q).geometry.radiusKind, "polygon section of u.tif");
    LabSimulationRequest t;
    t.test = TestKind::Tension;
    t.length_mm = 10.0;
    t.grip_mm = 5.0;  // two 5 mm grips leave nothing of a 10 mm specimen
    EXPECT_FALSE(errorOf(t).empty());
    t.grip_mm = 2.0;
    EXPECT_DOUBLE_EQ(assembleRun(t).protocol.grip_m, 2e-3);
}

// Compression without a length: a cylinder two diameters long (L/D = 2) of the
// circle, or of the polygon's equal-area circle: a 4 mm square has
// r = sqrt(16 / pi) mm, so L = 4 r = 9.027 mm. The study's 3 mm/min and 5 mm.
TEST(LabSimulationRequest, CompressionDefaultsToAShortCylinderAtTheStudysSpeed) {
    LabSimulationRequest q;
    q.test = TestKind::Compression;
    q.radius_mm = 2.0;
    AssembledRun a = assembleRun(q);
    EXPECT_DOUBLE_EQ(a.geometry.length_m, 8e-3);
    q.speed = 3.0;  // in the study's unit for compression, mm/min
    q.end = 5.0;
    a = assembleRun(q);
    EXPECT_DOUBLE_EQ(a.protocol.rateSi, 3e-3 / 60.0);
    EXPECT_DOUBLE_EQ(a.protocol.endDisplacement, 5e-3);
    EXPECT_EQ(a.protocol.direction, TwistDirection::None);
    q.radius_mm = 0.0;
    q.sectionPolygon_m = {{-2e-3, -2e-3}, {2e-3, -2e-3}, {2e-3, 2e-3}, {-2e-3, 2e-3}};
    a = assembleRun(q);
    EXPECT_NEAR(a.geometry.length_m, 4.0 * std::sqrt(16.0 / std::numbers::pi) * 1e-3, 1e-15);
    q.length_mm = 12.0;  // given: as given
    EXPECT_DOUBLE_EQ(assembleRun(q).geometry.length_m, 12e-3);
    // The other tests keep the study's 70 mm petiole.
    LabSimulationRequest t;
    t.test = TestKind::Tension;
    EXPECT_DOUBLE_EQ(assembleRun(t).geometry.length_m, 70e-3);
}

// The CLI's path (runLabSimulation: runDemTest and the lab's curve analysis)
// and calibration's (the SI request through DemSimulator and
// LabFeatureSimulator) read one request alike: the same lab features, bit for
// bit. A solver option that calibration's requests cannot carry is refused.
TEST(LabSimulationRequest, CalibrationsPathGivesTheCliPathsLabFeatures) {
    LabSimulationRequest q;
    q.test = TestKind::Bending;
    q.parameters = sim::loadPreset("study-calibrated");
    q.radius_mm = 2.0;
    q.length_mm = 20.0;
    q.span_mm = 14.0;
    q.end = 1.0;
    q.settings.preset = "coarse";
    NullFeedback fb;
    const LabSimulationOutcome cli = runLabSimulation(q, fb);
    ASSERT_TRUE(cli.lab.ok) << cli.lab.why;

    const SimulationRequest request = simulationRequestOf(assembleRun(q));
    EXPECT_EQ(request.protocol.extendUntilPeak, 1.0);  // a run of its own extent, as the CLI's
    fitting::LabFeatureSimulator calibration(std::make_unique<sim::DemSimulator>());
    const SimulationResult r = calibration.run(request, fb);
    for (const auto& [name, value] : cli.lab.features) {
        ASSERT_TRUE(r.features.count(name)) << name;
        EXPECT_EQ(r.features.at(name), value) << name;
    }
    EXPECT_TRUE(r.curve.y == cli.report.test.curve.y);

    q.settings.packing = "sc";
    EXPECT_THROW(simulationRequestOf(assembleRun(q)), Error);
}
