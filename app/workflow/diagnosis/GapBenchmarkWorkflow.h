#pragma once
// `petiolab gap-benchmark` below the CLI (issue 13 section 5): the diagnosis
// checked blind. Each case is a study generated from a truth of another
// construction than the model that diagnoses it: beam and shaft theory
// (ContinuumTruthStudy.h) with one effect of the catalogue at a random
// magnitude in its range (ContinuumTruthEffect.h), or none, with the
// specimen scatter, sensor noise, sampling and speeds of a lab (tension at
// two speeds, so that rate can be told). Each case costs a calibration and
// a diagnosis; the verdicts are scored against the truths
// (fitting/diagnosis/GapBenchmarkScore.h).
//
// The plan: case i (from 0) has truth [i mod (k + 2)] of the k effects and
// "none" twice, so 30 cases give 3 per effect and 6 effect-free ones for the
// catalogue of 8; its magnitude and the study's seed come from the
// benchmark's seed and i alone, so a larger --cases keeps the first cases.
//
// The folder: gap_benchmark.json (the design, checked on resume), case-NNN/
// study/ (the study the diagnosis sees, with its calibration/ and
// diagnosis/, run caches included), case-NNN/result.json (written last,
// atomically) and answers/case-NNN.json, the truth, outside every study
// folder: the diagnosis never reads it. A case with its result.json is not
// run again, and an interrupted one finds its runs in its caches, so an
// interrupted benchmark loses nothing.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/workflow/diagnosis/DiagnosisWorkflow.h"
#include "app/workflow/sample/ContinuumTruthStudy.h"
#include "core/Feedback.h"
#include "core/ParameterSet.h"
#include "fitting/diagnosis/GapBenchmarkScore.h"

namespace petiolab::app {

struct GapBenchmarkOptions {
    std::filesystem::path folder;
    int cases = 30;
    std::uint64_t seed = 1;
    std::vector<std::string> effects;  // truths drawn from; empty = the catalogue
    // The design of every case's study; its seed and effect are set per case.
    ContinuumTruthParameters design = defaultDesign();
    DiagnosisOptions diagnosis;        // gapMap.parameters: set per case from its calibration
    static ContinuumTruthParameters defaultDesign();
};

// What a case's calibration gives the diagnosis.
struct CaseCalibration {
    ParameterSet optimum;
    fitting::RunPoolStats runs;
};
using CaseCalibrator = std::function<CaseCalibration(const Study& study, Feedback& feedback)>;

struct GapBenchmarkCasePlan {
    int index = 0;
    ContinuumTruthEffect truth;
    std::uint64_t studySeed = 0;
    nlohmann::json toJson() const;
};

struct GapBenchmarkCase {
    GapBenchmarkCasePlan plan;
    fitting::GapBenchmarkOutcome outcome;
    int runsRequested = 0;
    int runsSimulated = 0;
    double wall_s = 0.0;
    bool resumed = false;  // read from its result.json, not run
    nlohmann::json toJson() const;
};

struct GapBenchmarkResult {
    std::vector<GapBenchmarkCase> cases;
    fitting::GapBenchmarkScore score;
    int runsRequested = 0;
    int runsSimulated = 0;
    double wall_s = 0.0;          // of this invocation
    double casesWall_s = 0.0;     // of every case when it ran, resumed ones included
    std::string summary;
    nlohmann::json toJson() const;
};

// The plan of case `index` (see above).
GapBenchmarkCasePlan planGapBenchmarkCase(const GapBenchmarkOptions& options, int index);

GapBenchmarkResult runGapBenchmark(const GapBenchmarkOptions& options, Simulator& simulator,
                                   const fitting::SimulatorFactory& factory, const CaseCalibrator& calibrate,
                                   Feedback& feedback);

}  // namespace petiolab::app
