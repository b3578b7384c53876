// The gap benchmark's score (fitting/diagnosis/GapBenchmarkScore.h) on a
// hand-worked set of six cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fitting/diagnosis/GapBenchmarkScore.h"

using namespace petiolab::fitting;

namespace {

GapBenchmarkOutcome outcome(std::string truth, std::string verdict, std::vector<std::string> ranked, double shrink = NAN) {
    GapBenchmarkOutcome o;
    o.truth = std::move(truth);
    o.verdict = std::move(verdict);
    o.ranked = std::move(ranked);
    o.shrinkMeasured = std::isfinite(shrink);
    o.heldOutShrink = shrink;
    return o;
}

}  // namespace

TEST(GapBenchmarkScore, SixCasesByHand) {
    // grips named (shrink 0.8); rate called shell_core with rate second (a
    // top-2 hit, shrink of rate 0.3); helical missed: verdict none, its first
    // ranked moisture; an effect-free case called none, another called
    // grip_compliance (a false alarm); grips named again (shrink 0.6).
    const std::vector<GapBenchmarkOutcome> cases{
        outcome("grip_compliance", "grip_compliance", {"grip_compliance", "rate"}, 0.8),
        outcome("rate", "shell_core", {"shell_core", "rate"}, 0.3),
        outcome("helical_fibres", "none", {"moisture", "helical_fibres"}),
        outcome("none", "none", {"rate"}),
        outcome("none", "grip_compliance", {"grip_compliance"}),
        outcome("grip_compliance", "grip_compliance", {"grip_compliance"}, 0.6)};
    const GapBenchmarkScore s = scoreGapBenchmark(cases);
    EXPECT_EQ(s.cases, 6);
    EXPECT_EQ(s.effectCases, 4);
    EXPECT_EQ(s.effectFreeCases, 2);
    EXPECT_DOUBLE_EQ(s.top1, 2.0 / 4.0);
    EXPECT_DOUBLE_EQ(s.top2, 3.0 / 4.0);   // rate second; helical's second guess was moisture
    EXPECT_DOUBLE_EQ(s.overallAccuracy, 3.0 / 6.0);
    EXPECT_DOUBLE_EQ(s.falseAlarmRate, 0.5);
    EXPECT_EQ(s.shrinkCases, 3);
    EXPECT_NEAR(s.meanHeldOutShrink, (0.8 + 0.3 + 0.6) / 3.0, 1e-12);
    EXPECT_EQ(s.halvedCases, 2);
    // Rows truth, columns verdict, "none" last.
    ASSERT_EQ(s.labels.back(), "none");
    const auto at = [&s](const std::string& t, const std::string& v) {
        const auto i = std::find(s.labels.begin(), s.labels.end(), t) - s.labels.begin();
        const auto j = std::find(s.labels.begin(), s.labels.end(), v) - s.labels.begin();
        return s.confusion.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(j));
    };
    EXPECT_EQ(at("grip_compliance", "grip_compliance"), 2);
    EXPECT_EQ(at("rate", "shell_core"), 1);
    EXPECT_EQ(at("helical_fibres", "none"), 1);
    EXPECT_EQ(at("none", "grip_compliance"), 1);
    EXPECT_EQ(at("none", "none"), 1);
    EXPECT_EQ(s.toJson().at("confusion").at("none").at("grip_compliance"), 1);
    EXPECT_NE(s.table().find("helical_fibres"), std::string::npos);
}

TEST(GapBenchmarkScore, WithoutEffectCasesTheAccuraciesAreUndefinedNotZero) {
    const GapBenchmarkScore s = scoreGapBenchmark({outcome("none", "none", {})});
    EXPECT_TRUE(std::isnan(s.top1));
    EXPECT_TRUE(s.toJson().at("top1_accuracy").is_null());
    EXPECT_DOUBLE_EQ(s.falseAlarmRate, 0.0);
    EXPECT_EQ(firstTwoAnswers(outcome("rate", "none", {"rate", "moisture"})), (std::vector<std::string>{"none", "rate"}));
}
