#pragma once
// The Simulation page: bond parameters with units and the shipped presets,
// the specimen (a circle of given radius, or the section outline of the
// Images page's analysed image), the test and its protocol, the resolution
// preset, seed and threads; Run starts runLabSimulation (the function behind
// `petiolab simulate`, so the page gives the CLI's numbers) as a job on the
// JobManager, with progress and cancel in the job dock. While it runs the
// curve grows live and the side view of the specimen shows the spheres
// coloured by displacement and the broken bonds (SimLiveCapture posts copies
// from the worker). A finished run can be exported (curve CSV, summary JSON,
// VTK series) and overlaid on a measured test of the same kind with R_k, R_f.
// Parameter edits are undoable (FormUndo), and a finished run is recorded in
// the study's results.simulations as an undoable edit.
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <QWidget>

#include "app/gui/SimLiveFrame.h"
#include "app/workflow/simulation/LabSimulationRequest.h"
#include "app/workflow/simulation/SimulatedRunAnalysis.h"
#include "core/ParameterSet.h"
#include "core/Simulator.h"
#include "sim/DemRun.h"

class QComboBox;
class QCustomPlot;
class QCPGraph;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTemporaryDir;

namespace petiolab::imaging {
struct SectionResult;
}

namespace petiolab::app {

class FormUndo;
class JobManager;
class SpecimenView;
class StudyDocument;

class SimulationPage : public QWidget {
    Q_OBJECT
public:
    // What a run takes, assembled from the widgets' request (SI inside).
    using Inputs = AssembledRun;
    // A run that reached its end. Its files stay in a temporary folder of the
    // page (runDemTest's outDir, plus the VTK series SimVtkRecorder wrote while
    // it ran) until the next run replaces it; export copies them atomically.
    struct FinishedRun {
        sim::DemRunReport report;
        Inputs inputs;
        std::shared_ptr<QTemporaryDir> folder;
        std::filesystem::path outDir;
        std::filesystem::path vtkDir;
        SimLiveFrame finalFrame;
        // The lab's analysis of the curve: what calibration compares, shown
        // before the solver's quick reads.
        app::SimulatedRunAnalysis lab;
    };

    SimulationPage(StudyDocument& doc, JobManager& jobs, QWidget* parent = nullptr);
    ~SimulationPage() override;

    void applyPreset(int index);
    // The widgets as a request in their own (lab) units, the one `petiolab
    // simulate` fills from its options; run() adds the output folder and the
    // live view. inputs() assembles it, and throws petiolab::Error on
    // inconsistent input.
    LabSimulationRequest request() const;
    Inputs inputs() const;
    int run();              // starts a run; returns its job id, 0 when it could not start
    void cancel();
    bool isRunning() const { return job_ != 0; }
    int jobId() const { return job_; }
    const FinishedRun* result() const { return result_.get(); }

    // The section of the Images page's result (outline around its centroid),
    // offered as the specimen's section; nullptr or an unscaled image withdraws it.
    void setSectionFrom(const imaging::SectionResult* section);
    bool hasSection() const { return !section_.empty(); }

    // Export of the finished run; throw petiolab::Error when there is none or a write fails.
    void exportCurveCsv(const std::filesystem::path& file) const;
    void exportSummaryJson(const std::filesystem::path& file) const;
    std::vector<std::filesystem::path> exportVtk(const std::filesystem::path& folder) const;

    // Measured test to overlay ("" = none); returns false when the study has no such test.
    bool setMeasuredTest(const std::string& testId);

    // For tests and the report.
    QLabel* statusLabel() const { return status_; }
    QLabel* similarityLabel() const { return similarity_; }
    QPushButton* runButton() const { return run_; }
    QPushButton* cancelButton() const { return cancel_; }
    QPushButton* exportCsvButton() const { return exportCsv_; }
    QCustomPlot* curvePlot() const { return plot_; }
    SpecimenView* specimenView() const { return view_; }
    QComboBox* presetCombo() const { return preset_; }
    QDoubleSpinBox* normalStiffnessSpin() const { return sn_; }
    QComboBox* testCombo() const { return test_; }
    QComboBox* qualityCombo() const { return quality_; }
    QComboBox* specimenCombo() const { return specimen_; }
    QComboBox* measuredCombo() const { return measured_; }
    QDoubleSpinBox* lengthSpin() const { return length_; }
    QDoubleSpinBox* radiusSpin() const { return radius_; }
    QDoubleSpinBox* spanSpin() const { return span_; }
    QDoubleSpinBox* gripSpin() const { return grip_; }
    QDoubleSpinBox* endSpin() const { return end_; }
    QDoubleSpinBox* rampSpin() const { return ramp_; }
    QDoubleSpinBox* speedSpin() const { return speed_; }
    QSpinBox* seedSpin() const { return seed_; }
    QSpinBox* threadsSpin() const { return threads_; }
    int liveFramesShown() const { return liveFrames_; }
    // The curve now on the plot (lab units), live or final.
    const std::vector<double>& shownCurveX() const { return shownX_; }
    const std::vector<double>& shownCurveY() const { return shownY_; }

signals:
    void runFinished(bool completed);

private:
    void testKindChanged(int index);
    void showLive(const SimLiveFrame& frame);
    void showCurve(const std::vector<double>& x, const std::vector<double>& y);
    void finish(const std::shared_ptr<FinishedRun>& run);
    void jobEnded(int id);
    void refillMeasured();
    void drawMeasured();
    void setButtons();
    void recordInStudy(const FinishedRun& r);
    void exportDialog(int what);
    TestKind kind() const;

    StudyDocument& doc_;
    JobManager& jobs_;
    std::vector<ParameterSet> presets_;
    QComboBox* preset_;
    QDoubleSpinBox* sn_;
    QDoubleSpinBox* st_;
    QDoubleSpinBox* sigma_;
    QDoubleSpinBox* tau_;
    QDoubleSpinBox* scale_;
    QComboBox* test_;
    QDoubleSpinBox* speed_;
    QComboBox* direction_;
    QDoubleSpinBox* span_;
    QDoubleSpinBox* grip_;
    QDoubleSpinBox* end_;
    QDoubleSpinBox* ramp_;  // its minimum: the default (one natural period)
    QDoubleSpinBox* length_;
    QComboBox* specimen_;
    QDoubleSpinBox* radius_;
    QComboBox* quality_;
    QSpinBox* seed_;
    QSpinBox* threads_;
    QPushButton* run_;
    QPushButton* cancel_;
    QPushButton* exportCsv_;
    QPushButton* exportJson_;
    QPushButton* exportVtk_;
    QComboBox* measured_;
    FormUndo* formUndo_ = nullptr;
    QLabel* similarity_;
    QLabel* status_;
    QCustomPlot* plot_;
    QCPGraph* simGraph_ = nullptr;
    QCPGraph* measGraph_ = nullptr;
    SpecimenView* view_;

    std::vector<std::pair<double, double>> section_;  // y, z in metres, around the centroid
    QString sectionLabel_;
    std::shared_ptr<FinishedRun> result_;
    int job_ = 0;
    int serial_ = 0;      // run counter: live frames of an older run are dropped
    int liveFrames_ = 0;
    std::vector<double> shownX_, shownY_;
};

}  // namespace petiolab::app
