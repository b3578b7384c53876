// Effect-free studies (issue 12, Done when): studies made from a
// continuum-mechanics truth (ContinuumTruthStudy.h: a homogeneous brittle bar
// through beam and shaft theory, with the lab's scatter and noise; not the DEM
// solver that is calibrated), calibrated as `petiolab calibrate STUDY --preset
// coarse` does with every other option at its default: joint targets, start
// and ranges from the data, leave-one-kind-out validation. The coarse
// bounds, against the lab's own group means:
//   slopes within 8 % as targets and 15 % held out,
//   peaks within 15 % as targets and 25 % held out.
// Two studies at opposite corners of the range (r 2 mm at E 30 MPa,
// r 5 mm at E 1 MPa, other seeds), each with tension and torsion. Bending is
// not among them: its peak cannot match with the tension peak on a continuum
// truth (the packing's own bending-to-tensile strength ratio, README), and its
// flexural period makes a calibration too slow for the suite; the bench's
// truth study (bench/calibration_bench) has all three kinds. The specimens are
// short (30 and 40 mm) so that one calibration with its validation takes a few
// minutes on two cores. The lab's grips are the model's clamps (a seventh of
// the length each, VirtualTestOptions::clampLengthFor): a study records no
// grip length, so a truth gripped otherwise would test that convention, not
// the calibration (with the truth's 10 mm grips on a 30 mm specimen the model's
// free length is twice the lab's, and the start reads E 2.2x too high).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include "app/workflow/calibration/CalibrationWorkflow.h"
#include "app/workflow/sample/ContinuumTruthStudy.h"
#include "core/Feedback.h"
#include "core/StudyIO.h"
#include "sim/DemSimulator.h"
#include "sim/ModelParameters.h"

using namespace petiolab;
using namespace petiolab::app;
namespace fs = std::filesystem;

namespace {

struct TruthCase {
    const char* name;
    std::uint64_t seed;
    double radius_mm, length_mm, youngs_MPa, tensile_MPa, shear_MPa;
};

void PrintTo(const TruthCase& c, std::ostream* os) { *os << c.name; }

bool isSlope(const std::string& feature) { return feature.rfind("slope_", 0) == 0; }
bool isPeak(const std::string& feature) { return feature.rfind("peak_", 0) == 0; }

class TruthStudyCalibration : public ::testing::TestWithParam<TruthCase> {};

TEST_P(TruthStudyCalibration, MeetsTheCoarseBoundsAsTargetsAndHeldOut) {
    const TruthCase& c = GetParam();
    const fs::path folder = fs::path(PETIOLAB_BINARY_DIR) / "test-tmp" / "truth-calibration" / c.name;
    fs::remove_all(folder);
    ContinuumTruthParameters p;
    p.seed = c.seed;
    p.radius_mm = c.radius_mm;
    p.length_mm = c.length_mm;
    p.span_mm = 0.5 * c.length_mm;  // no bending test; the generator checks it fits
    p.grip_mm = c.length_mm / 7.0;
    p.youngs_MPa = c.youngs_MPa;
    p.tensileStrength_MPa = c.tensile_MPa;
    p.shearStrength_MPa = c.shear_MPa;
    p.tensionPerGroup = 3;
    p.bendingPerGroup = 0;
    p.torsionPerGroupAndDirection = 3;
    NullFeedback quiet;
    ContinuumTruthStudy generated = generateContinuumTruthStudy(p, quiet);
    writeContinuumTruthStudy(generated, p, folder);

    const Study study = loadStudy(folder);
    CalibrationWorkflowOptions o;  // the command's defaults
    o.base = sim::loadPreset("study-calibrated");
    o.preset = "coarse";
    sim::DemSimulator dem;
    fitting::SimulatorFactory factory = [] { return std::make_unique<sim::DemSimulator>(); };
    const CalibrationWorkflowResult r = runCalibration(study, dem, factory, o, quiet);
    // The command's own files and summary, to read when a bound fails (ctest -V prints it).
    writeCalibration(r, folder / "calibration");
    std::cout << r.summary;

    int slopes = 0, peaks = 0;
    for (const auto& t : r.main.targets) {
        const double e = r.main.result.confirmedErrorPercent.at(t.id());
        if (isSlope(t.feature)) {
            EXPECT_LT(e, 8.0) << t.id() << " as a target";
            ++slopes;
        }
        if (isPeak(t.feature)) {
            EXPECT_LT(e, 15.0) << t.id() << " as a target";
            ++peaks;
        }
    }
    EXPECT_EQ(slopes, 2);
    EXPECT_EQ(peaks, 2);
    ASSERT_EQ(r.folds.size(), 2u);  // leave one kind out: tension, torsion
    int heldSlopes = 0, heldPeaks = 0;
    for (const auto& row : r.validationRows()) {
        ASSERT_TRUE(std::isfinite(row.relativeErrorPercent)) << row.test << "." << row.feature << ": " << row.note;
        if (isSlope(row.feature)) {
            EXPECT_LT(row.relativeErrorPercent, 15.0) << row.test << "." << row.feature << " held out";
            ++heldSlopes;
        }
        if (isPeak(row.feature)) {
            EXPECT_LT(row.relativeErrorPercent, 25.0) << row.test << "." << row.feature << " held out";
            ++heldPeaks;
        }
    }
    EXPECT_EQ(heldSlopes, 2);
    EXPECT_EQ(heldPeaks, 2);
}

INSTANTIATE_TEST_SUITE_P(EffectFree, TruthStudyCalibration,
                         ::testing::Values(TruthCase{"r2mm_E30MPa_seed3", 3, 2.0, 30.0, 30.0, 1.5, 1.0},
                                           TruthCase{"r5mm_E1MPa_seed5", 5, 5.0, 40.0, 1.0, 0.05, 0.035}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
