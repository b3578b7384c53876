// The diagnosis' verdict from its refitted candidates
// (app::rankRefitsAndChooseVerdict): an effect is the verdict only when it
// beats the scatter in the screening AND its refit shrinks the gap on the
// held-out tests (bootstrap interval above 0). Hand-made cases: the
// screening's pick whose held-out shrink may be nothing, a second candidate
// that shrinks more, and a study too small to hold tests out.
#include <gtest/gtest.h>

#include "app/workflow/diagnosis/ShrinkWorkflow.h"

using namespace petiolab;
using namespace petiolab::app;

namespace {

fitting::EffectScreeningResult screening(const std::string& verdict, std::vector<std::pair<std::string, bool>> beats) {
    fitting::EffectScreeningResult s;
    s.verdict = verdict;
    for (const auto& [effect, b] : beats) {
        fitting::EffectScore e;
        e.effect = effect;
        e.beatsScatter = b;
        e.magnitude = 1.0;
        s.ranking.push_back(e);
    }
    return s;
}

// A refit measured on one held-out cell, with this shrink and interval.
ShrinkResult refit(const std::string& effect, double shrink, double low, double high) {
    ShrinkResult r;
    r.effect = effect;
    r.cells.resize(1);
    r.measure.shrink = shrink;
    r.measure.low = low;
    r.measure.high = high;
    return r;
}

}  // namespace

TEST(DiagnosisVerdict, TheScreeningsPickStandsWhenItsRefitShrinksTheHeldOutGap) {
    std::vector<ShrinkResult> refits{refit("b", 0.2, -0.1, 0.4), refit("a", 0.7, 0.5, 0.8)};
    EXPECT_EQ(rankRefitsAndChooseVerdict(refits, screening("a", {{"a", true}, {"b", false}})), "a");
    EXPECT_EQ(refits.front().effect, "a");  // held-out order: the larger shrink first
}

// A screening's pick whose refit does not shrink the held-out gap (interval
// reaching 0) is a false alarm: none, even beside a candidate that shrinks it
// but does not beat the scatter.
TEST(DiagnosisVerdict, ARefitThatDoesNotShrinkTheHeldOutGapIsNoVerdict) {
    std::vector<ShrinkResult> refits{refit("a", 0.1, -0.05, 0.3), refit("b", 0.6, 0.2, 0.7)};
    EXPECT_EQ(rankRefitsAndChooseVerdict(refits, screening("a", {{"a", true}, {"b", false}})), "none");
}

// Two effects beating the scatter: the held-out shrink decides, not the
// screening's order.
TEST(DiagnosisVerdict, TheHeldOutShrinkOrdersCandidatesThatBothBeatTheScatter) {
    std::vector<ShrinkResult> refits{refit("a", 0.3, 0.1, 0.5), refit("b", 0.8, 0.6, 0.9)};
    EXPECT_EQ(rankRefitsAndChooseVerdict(refits, screening("a", {{"a", true}, {"b", true}})), "b");
}

// No refit could be measured on held-out tests: the screening's verdict
// stands (the shrink's note says why none was claimed).
TEST(DiagnosisVerdict, WithNothingHeldOutTheScreeningsVerdictStands) {
    ShrinkResult unmeasured;
    unmeasured.note = "the study has too few tests to hold any out of the refit";
    std::vector<ShrinkResult> refits{unmeasured};
    EXPECT_EQ(rankRefitsAndChooseVerdict(refits, screening("a", {{"a", true}})), "a");
    std::vector<ShrinkResult> none;
    EXPECT_EQ(rankRefitsAndChooseVerdict(none, screening("none", {})), "none");
}

// The control: the base parameters refitted alone shrink the held-out gap by
// 12 to 18 % (a calibration that was not at the gap map's own optimum). An
// effect whose shrink, 15 %, lies within that adds nothing the base could not
// do, however well it beats the scatter: none. One clearly beyond it stands.
TEST(DiagnosisVerdict, AnEffectMustShrinkTheHeldOutGapBeyondABaseOnlyRefit) {
    const ShrinkResult control = refit("no effect", 0.15, 0.12, 0.18);
    std::vector<ShrinkResult> weak{refit("a", 0.15, 0.14, 0.16)};
    EXPECT_EQ(rankRefitsAndChooseVerdict(weak, screening("a", {{"a", true}}), &control), "none");
    std::vector<ShrinkResult> strong{refit("a", 0.6, 0.4, 0.7)};
    EXPECT_EQ(rankRefitsAndChooseVerdict(strong, screening("a", {{"a", true}}), &control), "a");
}

// Both refits shrink a large gap by most of it, their intervals overlap; but
// replicate by replicate (the same held-out cells, the same bootstrap) the
// effect leaves a third of what the control leaves: it is the verdict. An
// effect no better than the control, replicate by replicate, is not.
TEST(DiagnosisVerdict, BeyondTheControlIsJudgedPairedOnTheSameReplicates) {
    auto measured = [](const std::string& effect, double shrink, double low, double high, std::vector<double> lossAfter) {
        ShrinkResult r = refit(effect, shrink, low, high);
        r.cells[0].test = "tension";
        r.measure.cells = 1;
        r.measure.lossAfter = lossAfter.front();
        r.measure.replicateLossAfter = std::move(lossAfter);
        return r;
    };
    const ShrinkResult control = measured("no effect", 0.96, 0.93, 0.963, {3.0, 2.5, 3.5, 3.2});
    std::vector<ShrinkResult> better{measured("a", 0.976, 0.94, 0.979, {1.0, 0.9, 1.2, 1.1})};
    EXPECT_EQ(rankRefitsAndChooseVerdict(better, screening("a", {{"a", true}}), &control), "a");
    EXPECT_TRUE(better[0].comparedWithControl);
    EXPECT_NEAR(better[0].beyondControl.gain, 1.0 - 1.0 / 3.0, 1e-12);
    std::vector<ShrinkResult> same{measured("a", 0.965, 0.94, 0.97, {2.9, 2.7, 3.4, 3.3})};
    EXPECT_EQ(rankRefitsAndChooseVerdict(same, screening("a", {{"a", true}}), &control), "none");
}
