#pragma once
// The Calibration page (issue 7): the designs of the study's calibration path
// as tables, "Run calibration" as a job on the JobManager (the DEM simulator,
// one per concurrent run; the CLI's default targets and held-out tests; a
// resolution preset, coarse by default), and the results: every design with
// its results, the ANOVA tables, the Pareto chart of the screening effects
// with Lenth's margins, the response-surface contour, the optimum, the
// validation beside the study's own errors and the curve overlays. Results
// are read from <study>/calibration/ (what `petiolab calibrate` writes, and
// what a run from this page writes too), through app/report's tables and
// figures, so the page, the report and the CLI show the same numbers.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <QWidget>

#include "app/report/CalibrationResults.h"
#include "app/report/ParetoChart.h"
#include "app/report/ResponseSurfaceFigure.h"
#include "app/workflow/calibration/CalibrationSetup.h"
#include "app/workflow/calibration/CalibrationWorkflow.h"
#include "fitting/calibration/RunPool.h"

class QComboBox;
class QCustomPlot;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTabWidget;
class QTableWidget;
class QVBoxLayout;

namespace petiolab::app {

class CalibrationSetupPanel;
class JobManager;
class StudyDocument;

class CalibrationPage : public QWidget {
    Q_OBJECT
public:
    CalibrationPage(StudyDocument& doc, JobManager& jobs, QWidget* parent = nullptr);

    // What a run uses: by default sim::DemSimulator and the Setup tab's
    // fields, which start at the CLI's defaults. Tests swap in a cheap
    // analytic simulator with its own base parameters, jobs and seed; the
    // fields still choose targets, held-out tests, ranges and factors.
    void setRunSetup(fitting::SimulatorFactory factory, CalibrationWorkflowOptions options);
    // The Setup tab (CalibrationSetupPanel) with the resolution preset: what
    // `petiolab calibrate` is given.
    CalibrationSetup setup() const;
    // Starts the run as a job; returns its id, 0 when no study is open or a
    // run is already going.
    int startCalibration();
    int runningJob() const { return job_; }

    // Shows results (the page keeps them until new ones replace them).
    void showResults(CalibrationResults results);
    // Loads <study>/calibration/ when it exists; false (status says why) when not.
    bool loadResultsFromStudy();
    const CalibrationResults* results() const { return results_ ? &*results_ : nullptr; }

    QTableWidget* screeningTable() const { return tables_.at("screening"); }
    QTableWidget* ccdTable() const { return tables_.at("ccd"); }
    // The chosen stage's "screening", "steepest", "steepest_path", "ccd",
    // "confirmation", "anova_screening", "coef_screening", "lenth",
    // "anova_ccd", "coef_ccd", "solutions"; and "final_confirmation",
    // "validation", "targets", "optimum", "identifiability", "curve_shape", "start"
    QTableWidget* table(const std::string& name) const { return tables_.at(name); }
    QLabel* statusLabel() const { return status_; }
    QPushButton* runButton() const { return run_; }
    QComboBox* presetCombo() const { return preset_; }
    QComboBox* stageCombo() const { return stage_; }
    QComboBox* targetCombo() const { return target_; }
    QComboBox* surfaceXCombo() const { return xFactor_; }
    QComboBox* surfaceYCombo() const { return yFactor_; }
    QTabWidget* tabs() const { return tabs_; }
    QCustomPlot* paretoPlot() const { return pareto_; }
    QCustomPlot* surfacePlot() const { return surface_; }
    const std::vector<QCustomPlot*>& overlayPlots() const { return overlays_; }
    const ParetoItems& paretoItems() const { return paretoItems_; }
    const ResponseSurfaceItems& surfaceItems() const { return surfaceItems_; }
    QPlainTextEdit* summaryView() const { return summary_; }
    CalibrationSetupPanel* setupPanel() const { return setupPanel_; }

private:
    void showPlannedDesigns();
    void onStudyOpened();
    void showStage();  // the chosen stage's designs, targets and surface factors
    void redrawFigures();
    void redrawSurface();
    QTableWidget* addTable(const std::string& name);

    StudyDocument& doc_;
    JobManager& jobs_;
    fitting::SimulatorFactory factory_;
    CalibrationWorkflowOptions options_;
    bool customSetup_ = false;
    std::optional<CalibrationResults> results_;
    int job_ = 0;

    std::map<std::string, QTableWidget*> tables_;
    QLabel* status_;
    QPushButton* run_;
    QComboBox* preset_;
    QComboBox* stage_;
    QComboBox* target_;
    QComboBox* xFactor_;
    QComboBox* yFactor_;
    QTabWidget* tabs_;
    QCustomPlot* pareto_;
    QCustomPlot* surface_;
    QWidget* overlayBox_;
    QVBoxLayout* overlayLayout_;
    std::vector<QCustomPlot*> overlays_;
    QPlainTextEdit* summary_;
    CalibrationSetupPanel* setupPanel_;
    ParetoItems paretoItems_;
    ResponseSurfaceItems surfaceItems_;
};

}  // namespace petiolab::app
