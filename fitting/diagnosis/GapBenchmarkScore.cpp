#include "fitting/diagnosis/GapBenchmarkScore.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace petiolab::fitting {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::vector<std::string> firstTwoAnswers(const GapBenchmarkOutcome& o) {
    std::vector<std::string> answers{o.verdict};
    for (const auto& e : o.ranked)
        if (e != o.verdict && e != "none") {
            answers.push_back(e);
            break;
        }
    return answers;
}

GapBenchmarkScore scoreGapBenchmark(const std::vector<GapBenchmarkOutcome>& outcomes) {
    GapBenchmarkScore s;
    for (const auto& o : outcomes)
        for (const auto* name : {&o.truth, &o.verdict})
            if (*name != "none" && std::find(s.labels.begin(), s.labels.end(), *name) == s.labels.end())
                s.labels.push_back(*name);
    s.labels.push_back("none");
    const auto index = [&s](const std::string& name) {
        return static_cast<std::size_t>(std::find(s.labels.begin(), s.labels.end(), name) - s.labels.begin());
    };
    s.confusion.assign(s.labels.size(), std::vector<int>(s.labels.size(), 0));
    int top1 = 0, top2 = 0, right = 0, alarms = 0;
    double shrinkSum = 0.0;
    for (const auto& o : outcomes) {
        ++s.cases;
        ++s.confusion[index(o.truth)][index(o.verdict)];
        if (o.verdict == o.truth) ++right;
        if (o.truth == "none") {
            ++s.effectFreeCases;
            if (o.verdict != "none") ++alarms;
            continue;
        }
        ++s.effectCases;
        if (o.verdict == o.truth) ++top1;
        const auto two = firstTwoAnswers(o);
        if (std::find(two.begin(), two.end(), o.truth) != two.end()) ++top2;
        if (o.shrinkMeasured && std::isfinite(o.heldOutShrink)) {
            ++s.shrinkCases;
            shrinkSum += o.heldOutShrink;
            if (o.heldOutShrink >= 0.5) ++s.halvedCases;
        }
    }
    s.top1 = s.effectCases ? static_cast<double>(top1) / s.effectCases : kNaN;
    s.top2 = s.effectCases ? static_cast<double>(top2) / s.effectCases : kNaN;
    s.overallAccuracy = s.cases ? static_cast<double>(right) / s.cases : kNaN;
    s.falseAlarmRate = s.effectFreeCases ? static_cast<double>(alarms) / s.effectFreeCases : kNaN;
    s.meanHeldOutShrink = s.shrinkCases ? shrinkSum / s.shrinkCases : kNaN;
    return s;
}

nlohmann::json GapBenchmarkScore::toJson() const {
    nlohmann::json rows = nlohmann::json::object();
    for (std::size_t i = 0; i < labels.size(); ++i) {
        nlohmann::json row = nlohmann::json::object();
        for (std::size_t j = 0; j < labels.size(); ++j) row[labels[j]] = confusion[i][j];
        rows[labels[i]] = row;
    }
    return {{"labels", labels},
            {"confusion", rows},
            {"confusion_layout", "confusion[truth][verdict]"},
            {"cases", cases},
            {"effect_cases", effectCases},
            {"effect_free_cases", effectFreeCases},
            {"top1_accuracy", numberOrNull(top1)},
            {"top2_accuracy", numberOrNull(top2)},
            {"overall_accuracy", numberOrNull(overallAccuracy)},
            {"false_alarm_rate", numberOrNull(falseAlarmRate)},
            {"mean_held_out_shrink", numberOrNull(meanHeldOutShrink)},
            {"shrink_cases", shrinkCases},
            {"halved_cases", halvedCases}};
}

std::string GapBenchmarkScore::table() const {
    std::size_t width = 6;
    for (const auto& l : labels) width = std::max(width, l.size());
    const int first = static_cast<int>(std::max<std::size_t>(width, 15)) + 2;
    std::ostringstream o;
    o << std::left << std::setw(first) << "truth \\ verdict";
    for (const auto& l : labels) o << std::setw(static_cast<int>(width) + 1) << l;
    o << "\n";
    for (std::size_t i = 0; i < labels.size(); ++i) {
        int n = 0;
        for (int c : confusion[i]) n += c;
        if (n == 0) continue;  // a verdict no case had as its truth
        o << std::setw(first) << labels[i];
        for (int c : confusion[i]) o << std::setw(static_cast<int>(width) + 1) << c;
        o << "\n";
    }
    return o.str();
}

}  // namespace petiolab::fitting
