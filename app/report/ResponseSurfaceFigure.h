#pragma once
// The response-surface contour of a calibration: the fitted quadratic of the
// CCD over two chosen factors (the others held at the optimum) as a colour
// map with iso-lines, the target's contour drawn bold, the CCD's design
// points as a scatter and the optimum marked. Axes in the factors' SI units.
// The Calibration page and the report draw it with this one function.
#include <optional>
#include <string>

#include "app/report/CalibrationResults.h"

class QCustomPlot;
class QCPColorMap;
class QCPGraph;

namespace petiolab::app {

struct ResponseSurfaceItems {
    QCPColorMap* map = nullptr;
    QCPGraph* designPoints = nullptr;
    QCPGraph* optimum = nullptr;
    int xFactor = 0, yFactor = 1;        // indices into ccd_coding
    double optimumX = 0, optimumY = 0;   // actual units
    std::optional<double> optimumPredicted;  // the optimiser's prediction there
    std::string error;                   // non-empty when nothing could be drawn
};

// Of one calibration stage's CCD ("stiffness", "strength"). Factor indices
// default to the first two CCD factors. Never throws: a
// result without a usable CCD draws a message and says why in error.
ResponseSurfaceItems drawResponseSurface(QCustomPlot& plot, const CalibrationResults& results, const std::string& stage,
                                         const std::string& targetId, int xFactor = 0, int yFactor = 1,
                                         int gridSize = 121);

}  // namespace petiolab::app
