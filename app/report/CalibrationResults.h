#pragma once
// The results of `petiolab calibrate` as the Calibration page and the report
// show them. Both read the SAME files the CLI writes into <study>/calibration/
// (calibration.json for the analyses, the stage CSVs for every design with its
// results, summary.txt), and a result still in memory after a GUI run goes
// through the same parser (its toJson() and toCsv() texts), so the screen, the
// report and the CLI cannot show different numbers.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/Curve.h"
#include "core/Study.h"

namespace petiolab::app {

struct CalibrationWorkflowResult;

// One stage CSV (a design with its results): header and cells as written,
// plus the numbers parsed from them.
struct CalibrationStageTable {
    std::string name;
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> text;  // cells as in the file
    std::vector<std::vector<double>> values;     // NaN where a cell is not a number
    int column(const std::string& name) const;   // -1 when absent
};

// A measured curve beside the curve the calibrated model simulated for the
// same test (a held-out test, or a calibration target's confirmation run).
struct CalibrationOverlay {
    std::string test;   // "tension", "torsion", "bending"
    std::string role;   // "validation" or "calibration target"
    Curve measured;     // may be empty when the study has no curve of that kind
    Curve simulated;
};

struct CalibrationResults {
    std::filesystem::path folder;   // empty for a result that was never written
    nlohmann::json json;            // calibration.json
    std::string summary;            // summary.txt
    // "<stage>_screening", "<stage>_steepest", "<stage>_ccd",
    // "<stage>_confirmation" per calibration stage (stiffness, strength), then
    // "confirmation" (every target at the optimum).
    std::vector<CalibrationStageTable> stages;
    std::vector<CalibrationOverlay> overlays;

    const CalibrationStageTable* stage(const std::string& name) const;
    std::vector<std::string> stageNames() const;         // the calibration stages that ran, in order
    const nlohmann::json& stageJson(const std::string& stage) const;  // empty object when absent
    std::vector<std::string> targetIds(const std::string& stage) const;  // e.g. "bending.peak_force_N"
    std::vector<std::string> significantFactors(const std::string& stage) const;
    // The Lenth analysis of a stage's screening for one target (null when none).
    const nlohmann::json* lenth(const std::string& stage, const std::string& targetId) const;
    // A stage's screening or CCD fit (`design` "screening" or "ccd") of a target.
    const nlohmann::json* fit(const std::string& stage, const std::string& design, const std::string& targetId) const;
};

// Parses one stage CSV (as CalibrationStage::toCsv writes it).
CalibrationStageTable parseStageCsv(const std::string& name, const std::string& csv, const std::string& fileForErrors);

// Reads <folder>/calibration.json, the stage CSVs and summary.txt. Throws
// petiolab::Error naming the file when one is missing or unreadable.
CalibrationResults loadCalibrationResults(const std::filesystem::path& folder);

// The folder <study>/calibration when it holds a calibration.json.
std::optional<std::filesystem::path> calibrationFolderOf(const Study& study);

// A result in memory (a GUI run), through the same texts the files hold; the
// overlays come from the run's own simulated curves.
CalibrationResults calibrationResultsOf(const CalibrationWorkflowResult& result, const std::string& summaryText);

// Overlays for results read from disk: the curves the calibration wrote into
// <folder>/curves/<test>_simulated.csv and _measured.csv when present; else
// the simulated curves of the runs at the calibrated optimum, found in the
// run cache (<folder>/cache, whose entries carry their full input), beside
// the study's first curve of the same test kind.
void attachOverlaysFromCache(CalibrationResults& results, const Study& study);

}  // namespace petiolab::app
