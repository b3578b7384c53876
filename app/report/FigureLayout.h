#pragma once
// A fresh QCustomPlot layout for a figure: a title row over one axis rect,
// the plot's default axis and legend pointers re-pointed at it. Figure
// functions draw into the same widget again and again (the GUI redraws on
// every change), so each draw starts from this clean state.
#include <string>

class QCustomPlot;
class QCPAxisRect;

namespace petiolab::app {

QCPAxisRect* resetFigureLayout(QCustomPlot& plot, const std::string& title);

// Ends a figure of curves from the origin: axis labels, axes fitted to the
// data from 0, the legend shown, replotted.
void finishCurvePlot(QCustomPlot& plot, const std::string& xLabel, const std::string& yLabel);

}  // namespace petiolab::app
