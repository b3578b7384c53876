#pragma once
// Grouped bar chart of one quantity (e.g. G_MPa) by part × direction, one bar
// per moisture group, error bars = SD. Drawn for the Curves page and for the
// report by the same function.
#include <string>
#include <vector>

#include "app/workflow/StudyAnalysis.h"

class QCustomPlot;

namespace petiolab::app {

// Returns the number of bars drawn (0 when no group carries the quantity).
// testKind "" takes the quantity of every test kind; "peak_force_N" exists for
// tension and bending alike, so the report names the kind.
int drawGroupChart(QCustomPlot& plot, const std::vector<GroupRow>& groups, const std::string& quantity,
                   const std::string& testKind = "");

// The quantities present in groups, in first-seen order.
std::vector<std::string> groupQuantities(const std::vector<GroupRow>& groups);

}  // namespace petiolab::app
