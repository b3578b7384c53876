#pragma once
// The calibration section of the study report: the same tables and figures
// (Pareto chart, response surface, overlays) the Calibration page shows,
// from the same CalibrationResults.
#include "app/report/CalibrationResults.h"
#include "app/report/ReportDocument.h"

namespace petiolab::app {

void addCalibrationSection(ReportDocument& doc, const CalibrationResults& results);

}  // namespace petiolab::app
