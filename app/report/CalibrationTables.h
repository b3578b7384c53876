#pragma once
// The calibration's tables (designs with results, ANOVAs, coefficients, the
// steepest path, the optimum, the validation beside the study's own errors),
// built once from CalibrationResults and shown by the Calibration page and
// printed in the report, with the same rounding.
#include <string>
#include <vector>

#include "app/report/CalibrationResults.h"
#include "app/report/ReportTable.h"

namespace petiolab::app {

// Every run of a stage: point, replicate, seed as written; factors (SI), coded
// settings, target values and the combined error to 4 significant digits.
ReportTable calibrationStageTable(const CalibrationStageTable& stage, const std::string& title);

// The ANOVA of a calibration stage's fit for one target (`design`
// "screening" or "ccd"): source, SS, df, MS, F, p.
ReportTable calibrationAnovaTable(const CalibrationResults& r, const std::string& stage, const std::string& design,
                                  const std::string& targetId);

// Coefficients of that fit (coded units) with SE, t, p, and R², adj. R²,
// pred. R² in the title.
ReportTable calibrationCoefficientTable(const CalibrationResults& r, const std::string& stage,
                                        const std::string& design, const std::string& targetId);

// Lenth's effects of a stage's screening: effect, |effect|, t ratio, > ME, > SME.
ReportTable lenthTable(const CalibrationResults& r, const std::string& stage, const std::string& targetId);

// A stage's steepest path: every step, its error, the best one, and whether it
// left the screening range.
ReportTable steepestPathTable(const CalibrationResults& r, const std::string& stage);

// Calibrated value of every factor with the stage that set it, its start, its
// CCD range, its 95 % interval and whether the targets determine it.
ReportTable optimumTable(const CalibrationResults& r);
// A stage's ranked optimiser solutions.
ReportTable solutionsTable(const CalibrationResults& r, const std::string& stage);

// Calibration targets: measured (± its standard error, n, weight), the final
// confirmation run, R_f.
ReportTable confirmationTable(const CalibrationResults& r);

// Held-out tests: which fold, measured, simulated, R_f, R_k, the study's R_f
// and R_k (Zhang et al. 2025) and whether we beat it.
ReportTable validationTable(const CalibrationResults& r);

// Where the calibration started: the moduli and strengths the data gave, the
// packing's effective-property map, and the ranges.
ReportTable startTable(const CalibrationResults& r);

// Identifiability at the optimum: rank, condition number and each
// parameter's verdict; and what each validation fold left undetermined.
ReportTable identifiabilityTable(const CalibrationResults& r);

// The curve-shape gate of every calibrated test: R_k, distance, pass or why not.
ReportTable curveShapeTable(const CalibrationResults& r);

// Column names of the stage tables: the study's symbols for the five bond
// factors (S_n, S_t, σ_max, τ_max, R_B/r) with their units; others unchanged.
std::string shortFactorName(const std::string& column);

// A JSON number (or null) in the tables' format.
std::string jsonCell(const nlohmann::json& v, int digits = 4);

}  // namespace petiolab::app
