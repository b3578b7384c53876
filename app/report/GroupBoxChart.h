#pragma once
// Grouped box charts of one quantity by part × moisture group × direction
// (Tukey 1977: box = quartiles, whiskers to the furthest value within
// 1.5 IQR of the box, every value drawn as a point), beside the bar charts
// of GroupChart.h, for the Curves page and the report.
#include <optional>
#include <string>
#include <vector>

#include "app/workflow/StudyAnalysis.h"

class QCustomPlot;

namespace petiolab::app {

struct BoxStatistics {
    int n = 0;
    double q1 = 0, median = 0, q3 = 0;
    double lowerWhisker = 0, upperWhisker = 0;  // data values, not fences
    std::vector<double> outliers;               // beyond the whiskers
};

// Quartiles by linear interpolation between order statistics (Hyndman & Fan
// 1996 type 7, R's and NumPy's default). Throws Error for no values.
BoxStatistics boxStatistics(std::vector<double> values);

// The per-test value of a group quantity ("G_MPa", "peak_torque_Nmm",
// "slope_Nmm_per_rad", "peak_force_N", "stiffness_N_per_mm"), as the study
// analysis computes the groups from it; nothing when the test has none.
std::optional<double> groupQuantityValue(const TestAnalysis& test, const std::string& quantity);

// One group's values: tests of testKind in (part, moisture, direction);
// direction "" matches any (force tests are not grouped by direction).
std::vector<double> groupValues(const StudyAnalysisResult& analysis, const std::string& quantity,
                                const std::string& testKind, const std::string& part, const std::string& moisture,
                                const std::string& direction);

// Returns the number of boxes drawn.
int drawGroupBoxChart(QCustomPlot& plot, const StudyAnalysisResult& analysis, const std::string& quantity,
                      const std::string& testKind);

}  // namespace petiolab::app
