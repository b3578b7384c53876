#pragma once
// How much of the gap closes once the diagnosed effect is added (issue 13
// section 4), measured on tests held out of the refit:
//  - the folds hold out whole conditions when the study's design has them:
//    each moisture group in turn (across every test kind), else each part;
//    a study with neither is split in halves, every other test of each group
//    (by specimen, so a specimen's features stay together). Test kinds are
//    not folds: an effect may act on one kind only (grips on the clamped
//    tests), and its amount cannot be learnt from the others;
//  - per fold, the base parameters and the effect's magnitude are refitted on
//    the cells of the tests kept (fitting::refitWithEffect: one Gauss-Newton
//    step from the calibration through the screening's simulated
//    sensitivities), and the refitted model is SIMULATED at the screening's
//    seed for the groups the held-out tests lie in, so the gap after is a
//    run's, not the linear model's;
//  - each cell of the held-out tests has its gap before (the calibration at
//    that seed) and after; overall, capped squares (fitting::measureShrink),
//    with a percentile bootstrap over the held-out specimens (the refit held
//    fixed; a group's tests drawn once for all its features);
//  - the refit on every test gives the refitted model reported beside it,
//    simulated too; its gap is in-sample and labelled so, never the shrink.
#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "app/workflow/diagnosis/GapMapWorkflow.h"
#include "core/Curve.h"
#include "fitting/diagnosis/EffectRefit.h"
#include "fitting/diagnosis/EffectScreening.h"
#include "fitting/diagnosis/HeldOutShrink.h"

namespace petiolab::app {

// The screening's matrices, row for row over its cells.
struct ScreenedCells {
    std::vector<const fitting::GapCell*> cells;
    Eigen::VectorXd z;                  // standardised gaps
    Eigen::MatrixXd base;               // per unit of each base parameter's log
    std::map<std::string, double> at0;  // the calibration's cells at the screening's seed, by cellKey
    std::vector<std::string> baseParameters;
};

// One effect, or two the tests cannot tell apart refitted together.
struct ShrinkEffect {
    std::string name;                  // "grip_compliance", or "a + b"
    std::vector<std::string> effects;  // the catalogue's names, one per column
    Eigen::MatrixXd change;            // cells x effects: standardised change at the typical magnitude
    std::vector<double> reach;         // per effect: largest plausible magnitude, in typicals
    bool isVerdict = false;
};

struct ShrinkRunOptions {
    std::string preset = "coarse";
    std::uint64_t seed = 1;
    int stage = 0;               // the screening's seed stage: the same packing as at0
    double falseDiscoveryRate = 0.05;
    int bootstrapReplicates = 400;
    double huberCap = 10.0;  // the refit's Huber weights and the shrink's loss cap
    // Gauss-Newton steps of each refit: the first from the screening's cells
    // at the calibration, each further one (a chord step, the same
    // sensitivities) from the cells simulated at the last step, on the refit's
    // own tests. 1 = the linearised step alone.
    int refitSteps = 2;
};

struct ShrinkFold {
    std::string heldOut;  // "moisture group II", "part tip", "half 1 of the tests"
    int heldOutCells = 0;
    fitting::EffectRefitStep step;
    std::map<std::string, double> parameters;  // the refitted values (SI)
};

struct ShrinkCellRow {
    std::string test;  // the group's label
    std::string feature, phase, contrast, scale, fold;
    double gapBefore = 0.0, gapAfter = 0.0;  // model - lab on the cell's scale
    double zBefore = 0.0, zAfter = 0.0;      // over the cell's standard error
};

// A held-out test group's curves: the lab's (the group's first test), the
// calibrated model's and the refitted model's with the effect, both at the
// screening's seed, in SI.
struct HeldOutCurve {
    std::string group;  // the group's label
    std::string fold;
    TestKind kind = TestKind::Tension;
    Curve measured;     // empty when the group's tests have no curve
    Curve baseline;
    Curve withEffect;
};

struct ShrinkResult {
    std::string effect;        // empty: none measured (note says why); "a + b" for two together
    std::vector<std::string> effectNames;  // the catalogue's names refitted
    const std::vector<std::string>& effects() const { return effectNames; }
    bool isVerdict = false;
    std::string note;
    std::vector<ShrinkFold> folds;
    std::vector<ShrinkCellRow> cells;   // every held-out cell, once
    // Per fold, the first held-out group of each test kind and twist
    // direction (diagnosis.json
    // "held_out_curves": what the Diagnosis page and the report overlay).
    std::vector<HeldOutCurve> curves;
    nlohmann::json curvesJson() const;
    fitting::ShrinkMeasure measure;
    // Against the control, where one was measured on the same held-out
    // cells (rankRefitsAndChooseVerdict fills it).
    fitting::ControlComparison beyondControl;
    bool comparedWithControl = false;
    ShrinkFold refittedModel;           // on every cell (in-sample)
    fitting::ShrinkMeasure inSample;    // its gap on every cell: NOT a shrink
    bool measured() const { return !cells.empty(); }
    nlohmann::json rowsJson() const;     // diagnosis.json "shrink"
    nlohmann::json summaryJson() const;  // diagnosis.json "shrink_summary"
    std::string summary() const;
};

ShrinkResult measureHeldOutShrink(const GapMapWorkflowResult& gapMap, const ScreenedCells& screened,
                                  const ShrinkEffect& effect, const std::vector<ParameterSpec>& specs,
                                  const ParameterSet& calibrated, fitting::RunPool& pool,
                                  const ShrinkRunOptions& options, Feedback& feedback);

// True when the two were measured on the same held-out cells, in order.
bool sameHeldOutCells(const ShrinkResult& a, const ShrinkResult& b);

// Sorts the refitted candidates in held-out order (largest held-out shrink
// first; one whose shrink could not be measured last) and returns the
// verdict: the first that beats the scatter in the screening AND shrinks the
// held-out gap, its bootstrap interval above 0 and, given the control
// `baseOnly` (the base parameters refitted the same way without any effect),
// beyond the control too: the effect must add to what a refit of the base
// alone achieves on the held-out tests. Where both were measured on the same
// cells with the same bootstrap replicates, that is the paired comparison
// (fitting::compareWithControl: the share of the gap the control leaves that
// the effect closes, its interval above 0); else the effect's interval must
// lie above the control's. "none" when none does. Where no candidate could be
// measured on held-out tests (a study too small to hold any out), the
// screening's verdict stands, and the shrink's note says why.
std::string rankRefitsAndChooseVerdict(std::vector<ShrinkResult>& refits, const fitting::EffectScreeningResult& screening,
                                       const ShrinkResult* baseOnly = nullptr);

}  // namespace petiolab::app
