#pragma once
// How well the diagnosis named the effects of a blind benchmark (issue 13
// section 5): each case's truth (an effect of the catalogue, or "none")
// against the diagnosis's verdict and its ranking.
//  - The confusion matrix: truth rows x verdict columns, "none" included.
//  - Top-1 accuracy over the cases with an effect: the verdict is the truth.
//  - Top-2: the truth is among the diagnosis's first two answers: the verdict
//    and the next-ranked effect, or where the verdict is none, its first
//    ranked effect (the second guess).
//  - The false-alarm rate: effect-free cases given an effect.
//  - The mean held-out shrink where the right effect was refitted (the gap on
//    tests held out of the refit, DiagnosisWorkflow.h), over those cases.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace petiolab::fitting {

struct GapBenchmarkOutcome {
    std::string truth;                // effect name or "none"
    std::string verdict;              // effect name or "none"
    std::vector<std::string> ranked;  // the diagnosis's ranking, best first (verdict first where named)
    // The held-out shrink of the truth's effect where the diagnosis refitted
    // it (NaN otherwise), and its bootstrap interval.
    double heldOutShrink = 0.0;
    double shrinkLow = 0.0;
    double shrinkHigh = 0.0;
    bool shrinkMeasured = false;
};

struct GapBenchmarkScore {
    std::vector<std::string> labels;        // rows and columns: the truths' and verdicts' names, "none" last
    std::vector<std::vector<int>> confusion;  // [truth][verdict]
    int cases = 0;
    int effectCases = 0;
    int effectFreeCases = 0;
    double top1 = 0.0;            // over effect cases; NaN without any
    double top2 = 0.0;
    double overallAccuracy = 0.0; // verdict == truth over every case, "none" included
    double falseAlarmRate = 0.0;  // over effect-free cases; NaN without any
    double meanHeldOutShrink = 0.0;  // NaN where the right effect was never refitted
    int shrinkCases = 0;
    int halvedCases = 0;          // of those, the held-out gap at least halved
    nlohmann::json toJson() const;
    std::string table() const;    // the confusion matrix as text
};

// The first two answers a diagnosis gives (see above).
std::vector<std::string> firstTwoAnswers(const GapBenchmarkOutcome& outcome);

GapBenchmarkScore scoreGapBenchmark(const std::vector<GapBenchmarkOutcome>& outcomes);

}  // namespace petiolab::fitting
