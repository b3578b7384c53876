#pragma once
// A measured curve with the curve the calibrated model simulated for the
// same test, in lab units (|y| so the two sign conventions compare), for the
// Calibration page and the report.
#include "app/report/CalibrationResults.h"

class QCustomPlot;
class QCPGraph;

namespace petiolab::app {

struct OverlayItems {
    QCPGraph* measured = nullptr;
    QCPGraph* simulated = nullptr;
};

OverlayItems drawOverlayFigure(QCustomPlot& plot, const CalibrationOverlay& overlay);

}  // namespace petiolab::app
