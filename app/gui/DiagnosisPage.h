#pragma once
// The Diagnosis page (issue 13): "Run diagnosis" as a job on the JobManager
// (progress and cancel in the job dock; the DEM simulator, one per concurrent
// run; the calibrated model from <study>/calibration/optimum.json; a
// resolution preset, coarse by default), and the results: the gap heat map,
// the verdict, the ranking of the screened effects, the held-out shrink (a
// figure of each held-out cell before and after, and its table) and what the
// tests cannot tell. Results are read from <study>/diagnosis/diagnosis.json (what
// `petiolab diagnose` writes, and what a run from this page writes too), with
// the report's table and figure functions, so page, report and CLI agree.
#include <optional>

#include <QWidget>
#include <nlohmann/json.hpp>

#include "app/report/GapHeatMapFigure.h"
#include "app/report/HeldOutCurvesFigure.h"
#include "app/report/ShrinkFigure.h"
#include "app/workflow/diagnosis/DiagnosisWorkflow.h"

class QComboBox;
class QCustomPlot;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTabWidget;
class QTableWidget;

namespace petiolab::app {

class JobManager;
class StudyDocument;

class DiagnosisPage : public QWidget {
    Q_OBJECT
public:
    DiagnosisPage(StudyDocument& doc, JobManager& jobs, QWidget* parent = nullptr);

    // What a run uses: by default sim::DemSimulator and the calibrated
    // optimum; tests swap in a stand-in and its parameters.
    void setRunSetup(fitting::SimulatorFactory factory, DiagnosisOptions options);
    // Starts the run as a job; returns its id, 0 when no study is open, no
    // calibrated model is found or a run is already going.
    int startDiagnosis();
    int runningJob() const { return job_; }

    void showDiagnosis(nlohmann::json diagnosis);
    bool loadResultsFromStudy();
    const nlohmann::json* diagnosis() const { return diagnosis_ ? &*diagnosis_ : nullptr; }

    QLabel* statusLabel() const { return status_; }
    QLabel* verdictLabel() const { return verdict_; }
    QPushButton* runButton() const { return run_; }
    QComboBox* presetCombo() const { return preset_; }
    QCustomPlot* heatMap() const { return heatMap_; }
    const GapHeatMapItems& heatMapItems() const { return heatMapItems_; }
    QTableWidget* rankingTable() const { return ranking_; }
    QTableWidget* limitsTable() const { return limits_; }
    QCustomPlot* shrinkPlot() const { return shrinkPlot_; }
    const ShrinkFigureItems& shrinkItems() const { return shrinkItems_; }
    QTableWidget* shrinkTable() const { return shrink_; }
    QLabel* shrinkLabel() const { return shrinkText_; }
    QComboBox* curvePicker() const { return curvePick_; }
    QCustomPlot* curvesPlot() const { return curvesPlot_; }
    const HeldOutCurveItems& curveItems() const { return curveItems_; }
    QPlainTextEdit* summaryView() const { return summary_; }

private:
    void onStudyOpened();
    void showHeldOutCurve(int index);

    StudyDocument& doc_;
    JobManager& jobs_;
    fitting::SimulatorFactory factory_;
    DiagnosisOptions options_;
    bool customSetup_ = false;
    std::optional<nlohmann::json> diagnosis_;
    int job_ = 0;

    QLabel* status_;
    QLabel* verdict_;
    QPushButton* run_;
    QComboBox* preset_;
    QTabWidget* tabs_;
    QCustomPlot* heatMap_;
    GapHeatMapItems heatMapItems_;
    QTableWidget* ranking_;
    QTableWidget* limits_;
    QCustomPlot* shrinkPlot_;
    ShrinkFigureItems shrinkItems_;
    QTableWidget* shrink_;
    QLabel* shrinkText_;
    QComboBox* curvePick_;
    QCustomPlot* curvesPlot_;
    HeldOutCurveItems curveItems_;
    QPlainTextEdit* summary_;
};

}  // namespace petiolab::app
