#pragma once
// `petiolab diagnose STUDY`: the gap map (GapMapWorkflow.h), then which
// unmodelled effect it points at (fitting/diagnosis/EffectScreening.h),
// screened from local sensitivities:
//  - every group's virtual test runs once more at one seed with each base
//    parameter of the calibration (the bond stiffnesses and strengths, by
//    role) 10 % up, and with each effect the simulator declares switched on
//    at its typical magnitude (ParameterSpec::typical), beside a run at the
//    calibrated values with the same seed, so the differences are the
//    parameters', not the packing's;
//  - each cell's change is read the way the gap map reads the cell, and over
//    the cell's standard error.
//  - then the top candidates of the screening (its verdict and the next best,
//    refitCandidates in all) are refitted for real (ShrinkWorkflow.h): with
//    the base parameters on all but one fold of tests (a linearised step,
//    then a chord step from the cells simulated there), simulated, the gap
//    measured on the fold held out. They are ranked by that held-out shrink;
//    the verdict is the first that beats the scatter in the screening and
//    shrinks the held-out gap (its bootstrap interval above 0, and above that
//    of the base parameters refitted alone, the control), else none;
//    where the verdict has a not-separable partner, the two are refitted
//    together as well.
// Written to STUDY/diagnosis/: diagnosis.json (verdict, ranking, gap_map,
// not_separable, not_testable, shrink, shrink_summary) and the gap map's own
// files.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/workflow/diagnosis/GapMapWorkflow.h"
#include "app/workflow/diagnosis/ShrinkWorkflow.h"
#include "fitting/diagnosis/EffectScreening.h"

namespace petiolab::app {

struct DiagnosisOptions {
    GapMapWorkflowOptions gapMap;
    std::vector<std::string> effects;  // empty = every effect the simulator declares
    double baseStep = 1.1;             // factor on each base parameter
    double alpha = 0.05;
    int bootstrapReplicates = 400;  // of the shrink's interval
    int refitCandidates = 2;        // how many of the screening's candidates are refitted for real
    int refitSteps = 2;             // Gauss-Newton steps of each refit (ShrinkRunOptions::refitSteps)
    // A cell the calibrated model misses by more than this many standard
    // errors is the model's own curve shape (the packing's start-up toe,
    // thousands off against a brittle lab curve), not an effect's: the
    // catalogue's effects move a feature by tens of standard errors at most.
    // Such cells stay in the gap map but are left out of the screening, the
    // refits and the shrink (model_form_cells), where their simulation noise
    // would outweigh every cell within reach.
    double modelFormLimit = 100.0;
};

struct DiagnosisResult {
    GapMapWorkflowResult gapMap;
    fitting::EffectScreeningResult screening;
    std::vector<std::string> baseParameters;
    std::vector<std::string> effects;
    // Each effect's parameters at its fitted magnitude (null + m (typical -
    // null), SI), for the effects with m > 0: the screening's estimate.
    std::map<std::string, std::map<std::string, double>> fittedParams;
    int screenedCells = 0;
    std::vector<std::string> modelFormCells;  // "group feature [contrast]: z", left out of the screening
    // The top candidates refitted, largest held-out shrink first, and the
    // verdict they give (rankRefitsAndChooseVerdict, ShrinkWorkflow.h).
    std::vector<ShrinkResult> refits;
    std::string verdict = "none";
    ShrinkResult shrink;  // the verdict's refit, else the best candidate's
    // The verdict refitted together with an effect the tests cannot tell it
    // from (not_separable), where there is one: diagnosis.json "shrink_pair".
    ShrinkResult pairShrink;
    // The control: the base parameters refitted the same way without an
    // effect (diagnosis.json "shrink_control"); a verdict must beat it.
    ShrinkResult baseOnly;
    fitting::RunPoolStats runs;  // of the screening and the shrink
    double wall_s = 0.0;
    std::string summary;
    nlohmann::json toJson() const;
    // The effects in diagnosis.json's ranking order: the refitted candidates
    // by held-out shrink, then the rest in the screening's order.
    std::vector<std::string> rankedEffects() const;
};

DiagnosisResult runDiagnosis(const Study& study, Simulator& simulator, const fitting::SimulatorFactory& factory,
                             const DiagnosisOptions& options, Feedback& feedback);

// diagnosis.json, diagnosis.txt and the gap map's files, each atomically.
void writeDiagnosis(const DiagnosisResult& result, const std::filesystem::path& folder);

}  // namespace petiolab::app
