#pragma once
// Pareto chart of the screening effects (Lenth 1989): |effect| bars sorted
// from the largest, the margin of error ME and the simultaneous margin SME as
// horizontal lines, bars above ME coloured. Drawn by the Calibration page and
// by the report with this one function.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

class QCustomPlot;
class QCPBars;
class QCPItemStraightLine;

namespace petiolab::app {

struct ParetoItems {
    std::vector<QCPBars*> bars;          // one plottable per colour class
    QCPItemStraightLine* me = nullptr;
    QCPItemStraightLine* sme = nullptr;
    std::vector<std::string> order;      // factor names, left to right
    std::vector<double> magnitudes;      // |effect|, left to right
};

// lenth: the screening's Lenth JSON (LenthAnalysis to_json); significant: the
// factors the calibration carried on (ANOVA p or ME), drawn in a second colour
// when they do not exceed ME. Draws a message instead when lenth is null.
ParetoItems drawParetoChart(QCustomPlot& plot, const nlohmann::json* lenth,
                            const std::vector<std::string>& significant, const std::string& title);

}  // namespace petiolab::app
