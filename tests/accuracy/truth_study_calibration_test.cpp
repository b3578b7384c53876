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
// short (30 and 45 mm, gripped 10 mm at each end, as every test records in
// grip_mm) so that one calibration with its validation takes a few minutes on
// two cores.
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
    // The model is gripped as the lab was, so the start reads the truth's own
    // modulus from the tension slope (within its specimens' 6 % scatter).
    EXPECT_NEAR(r.main.start.youngs_Pa / (c.youngs_MPa * 1e6), 1.0, 0.1);
    EXPECT_NE(r.summary.find("clamped 10 mm at each end (the study's grip_mm)"), std::string::npos);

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
    // Held out, one kind at a time. The bound holds wherever the fold claims
    // the prediction. Where the fold's own identifiability names the parameter
    // that governs the feature as not determined by the other kind, it does
    // not: the prediction then rests on an assumption the report states
    // (Poisson's ratio for a modulus, von Mises for a strength), and the test
    // asks for that statement instead. The governing parameter is the kind's
    // bond stiffness for a slope and its bond strength for a peak.
    ASSERT_EQ(r.folds.size(), 2u);  // leave one kind out: tension, torsion
    int bounded = 0, named = 0;
    for (const auto& fold : r.folds)
        for (const auto& row : fold.prediction.rows) {
            const std::string id = row.test + "." + row.feature;
            ASSERT_TRUE(std::isfinite(row.relativeErrorPercent)) << id << ": " << row.note;
            if (!isSlope(row.feature) && !isPeak(row.feature)) continue;
            const bool torsion = row.test == "torsion";
            const std::string governing = isSlope(row.feature)
                                              ? (torsion ? "bond_shear_stiffness_N_per_m3" : "bond_normal_stiffness_N_per_m3")
                                              : (torsion ? "bond_shear_strength_Pa" : "bond_normal_strength_Pa");
            const std::string* open = nullptr;
            for (const auto& note : fold.undetermined)
                if (note.find(governing) != std::string::npos) open = &note;
            std::cout << "held out " << id << ": R_f " << row.relativeErrorPercent << " %";
            if (open) {
                std::cout << ", not bounded; the fold says: " << *open << "\n";
                ++named;
                continue;
            }
            std::cout << "\n";
            EXPECT_LT(row.relativeErrorPercent, isSlope(row.feature) ? 15.0 : 25.0) << id << " held out";
            ++bounded;
        }
    EXPECT_EQ(bounded + named, 4);  // each kind's slope and peak
}

INSTANTIATE_TEST_SUITE_P(EffectFree, TruthStudyCalibration,
                         ::testing::Values(TruthCase{"r2mm_E30MPa_seed3", 3, 2.0, 30.0, 30.0, 1.5, 1.0},
                                           TruthCase{"r5mm_E1MPa_seed5", 5, 5.0, 45.0, 1.0, 0.05, 0.035}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
