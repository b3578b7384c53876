#pragma once
// What a study's own tests give a calibration (issue 12), below the widgets:
//  - the model section of each test kind: the equal-area circle of the
//    specimens' sections (their analysed images, else their section records),
//    with the words that say which; the 3.5 mm default only when the study has
//    neither, and said loudly;
//  - the default joint targets: every test kind's slope and peak, and its
//    displacement (angle) at the peak where its curves have a peak before
//    they end;
//  - each target's measured value (the group mean), its relative standard
//    error from the lab's replicates (stratified by part x moisture x
//    direction, so real differences between groups do not count as scatter)
//    and the inverse-variance weight that follows;
//  - each virtual test's extent: past the group's measured failure, so every
//    compared feature exists on both sides;
//  - the moduli and strengths the tests measure, for the calibration's start.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/workflow/StudyAnalysis.h"
#include "core/Study.h"
#include "fitting/calibration/CalibrationStart.h"
#include "fitting/calibration/CalibrationTarget.h"

namespace petiolab::app {

struct TargetOptions {
    double radius_m = 0.0;            // > 0: this circle for every test (the user's --radius-mm)
    std::string radiusKind = "as given";
    double extentMargin = 0.25;       // virtual tests run this far past the group's failure
    double validationMargin = 0.5;    // held-out tests further still, so their peak can show
    // A run whose curve still peaks at that extent goes on, up to this multiple
    // of it (SimulationProtocol::extendUntilPeak): a peak is never set by the cut.
    double extendUntilPeak = 2.0;
    // Only the tests this accepts count (held-out groups); empty = all.
    std::function<bool(const TestAnalysis&)> include;
};

// The circle standing in for the sections of one test kind's specimens.
struct ModelSection {
    double radius_m = 0.0;
    std::string source;  // e.g. "equal-area circle of 5 analysed section images (part middle)"
    bool isDefault = false;
};

ModelSection modelSection(const Study& study, const StudyAnalysisResult& analysis, TestKind kind,
                          const TargetOptions& options);

// "<kind>.<feature>" of every kind the study holds (see above), in the order
// tension, bending, torsion.
std::vector<std::string> defaultTargetSpecs(const StudyAnalysisResult& analysis, const TargetOptions& options = {});

// Targets for "<kind>.<feature>[:weight]" specs; the weight multiplies the
// inverse-variance one. Throws Error naming a spec the study cannot give.
std::vector<fitting::CalibrationTarget> measuredTargets(const Study& study, const StudyAnalysisResult& analysis,
                                                        const std::vector<std::string>& specs,
                                                        const TargetOptions& options);

// The moduli and strengths the study's tests of each kind measure (group
// means, SI), with the geometry the lab's formulas see.
std::vector<fitting::MeasuredMechanics> measuredMechanics(const std::vector<fitting::CalibrationTarget>& targets);

// A test kind's request at the study's geometry when it has no test of that
// kind (identifiability's candidates): default lab speed and extent.
fitting::CalibrationTarget candidateTarget(const Study& study, const StudyAnalysisResult& analysis, TestKind kind,
                                           const std::string& feature, const TargetOptions& options);

// The lab feature of one analysed test under the names of both sides of a
// target (fitting::labFeatureValues); G_MPa with the K the analysis chose.
std::optional<double> labFeature(const TestAnalysis& t, const std::string& feature);

// The kinds a calibration compares, in the order its targets are listed
// (the order of calibration.json's tables): every kind of test.
const std::vector<TestKind>& calibratedKinds();

// The slope and peak feature names of a kind, and its abscissa at the peak.
std::string slopeFeature(TestKind kind);
std::string peakFeature(TestKind kind);
std::string peakPositionFeature(TestKind kind);

}  // namespace petiolab::app
