#include "app/gui/DiagnosisPage.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include "app/gui/JobManager.h"
#include "app/gui/StudyDocument.h"
#include "app/gui/TableFill.h"
#include "app/report/DiagnosisReport.h"
#include "core/Error.h"
#include "sim/DemSimulator.h"
#include "sim/ModelParameters.h"

namespace petiolab::app {

DiagnosisPage::DiagnosisPage(StudyDocument& doc, JobManager& jobs, QWidget* parent)
    : QWidget(parent), doc_(doc), jobs_(jobs), status_(new QLabel), verdict_(new QLabel),
      run_(new QPushButton(tr("Run diagnosis"))), preset_(new QComboBox), tabs_(new QTabWidget),
      heatMap_(new QCustomPlot), ranking_(new QTableWidget), limits_(new QTableWidget), shrinkPlot_(new QCustomPlot),
      shrink_(new QTableWidget), shrinkText_(new QLabel), curvePick_(new QComboBox), curvesPlot_(new QCustomPlot),
      summary_(new QPlainTextEdit) {
    setObjectName("DiagnosisPage");
    status_->setObjectName("diagnosisStatus");
    status_->setWordWrap(true);
    verdict_->setObjectName("diagnosisVerdict");
    QFont bold = verdict_->font();
    bold.setBold(true);
    verdict_->setFont(bold);
    run_->setObjectName("runDiagnosis");
    preset_->setObjectName("diagnosisPreset");
    preset_->addItems({"coarse", "default", "fine"});  // use the calibration's
    heatMap_->setObjectName("gapHeatMap");
    ranking_->setObjectName("rankingTable");
    limits_->setObjectName("limitsTable");
    shrinkPlot_->setObjectName("shrinkPlot");
    shrink_->setObjectName("shrinkTable");
    shrinkText_->setObjectName("shrinkText");
    shrinkText_->setWordWrap(true);
    curvePick_->setObjectName("heldOutCurvePicker");
    curvesPlot_->setObjectName("heldOutCurvesPlot");
    for (QTableWidget* t : {ranking_, limits_, shrink_}) t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    summary_->setReadOnly(true);
    summary_->setObjectName("diagnosisSummary");
    factory_ = [] { return std::make_unique<sim::DemSimulator>(); };

    auto* bar = new QHBoxLayout;
    bar->addWidget(run_);
    bar->addWidget(new QLabel(tr("Resolution preset:")));
    bar->addWidget(preset_);
    bar->addSpacing(20);
    bar->addWidget(verdict_, 1);
    auto* rankingPage = new QWidget;
    {
        auto* l = new QVBoxLayout(rankingPage);
        l->addWidget(ranking_, 2);
        l->addWidget(limits_, 1);
    }
    auto* shrinkPage = new QWidget;
    {
        auto* l = new QVBoxLayout(shrinkPage);
        l->addWidget(shrinkText_);
        l->addWidget(shrinkPlot_, 2);
        l->addWidget(shrink_, 1);
    }
    auto* curvesPage = new QWidget;
    {
        auto* l = new QVBoxLayout(curvesPage);
        auto* pick = new QHBoxLayout;
        pick->addWidget(new QLabel(tr("Held-out group:")));
        pick->addWidget(curvePick_, 1);
        l->addLayout(pick);
        l->addWidget(curvesPlot_, 1);
    }
    tabs_->addTab(heatMap_, tr("Gap map"));
    tabs_->addTab(rankingPage, tr("Effects"));
    tabs_->addTab(shrinkPage, tr("Shrink"));
    tabs_->addTab(curvesPage, tr("Curves"));
    tabs_->addTab(summary_, tr("Summary"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(bar);
    layout->addWidget(status_);
    layout->addWidget(tabs_, 1);

    connect(run_, &QPushButton::clicked, this, [this] { startDiagnosis(); });
    connect(curvePick_, &QComboBox::currentIndexChanged, this, &DiagnosisPage::showHeldOutCurve);
    connect(&doc_, &StudyDocument::studyOpened, this, &DiagnosisPage::onStudyOpened);
    connect(&jobs_, &JobManager::jobFinished, this, [this](int id) {
        if (id != job_) return;
        job_ = 0;
        run_->setEnabled(true);
        preset_->setEnabled(true);
        const JobManager::Job* j = jobs_.job(id);
        if (j && j->state == JobManager::State::Cancelled)
            status_->setText(diagnosis_ ? tr("Diagnosis cancelled; the results shown are the earlier ones, unchanged.")
                                        : tr("Diagnosis cancelled; no results were written."));
    });
    heatMapItems_ = drawGapHeatMap(*heatMap_, nlohmann::json::object(), "Gap map");
    shrinkItems_ = drawShrinkFigure(*shrinkPlot_, nlohmann::json::object(), "Held-out shrink");
    curveItems_ = drawHeldOutCurves(*curvesPlot_, nlohmann::json::object());
    status_->setText(tr("Open a calibrated study and run the diagnosis (or `petiolab diagnose STUDY`)."));
}

void DiagnosisPage::setRunSetup(fitting::SimulatorFactory factory, DiagnosisOptions options) {
    factory_ = std::move(factory);
    options_ = std::move(options);
    customSetup_ = true;
}

void DiagnosisPage::onStudyOpened() {
    diagnosis_.reset();
    verdict_->clear();
    fillTable(*ranking_, ReportTable{});
    fillTable(*limits_, ReportTable{});
    fillTable(*shrink_, ReportTable{});
    shrinkText_->clear();
    curvePick_->clear();
    curveItems_ = drawHeldOutCurves(*curvesPlot_, nlohmann::json::object());
    summary_->clear();
    heatMapItems_ = drawGapHeatMap(*heatMap_, nlohmann::json::object(), "Gap map");
    shrinkItems_ = drawShrinkFigure(*shrinkPlot_, nlohmann::json::object(), "Held-out shrink");
    if (!loadResultsFromStudy())
        status_->setText(tr("No diagnosis of this study yet: run it (it needs the calibrated model in calibration/)."));
}

bool DiagnosisPage::loadResultsFromStudy() {
    if (!doc_.isOpen()) return false;
    try {
        auto d = loadDiagnosis(doc_.study());
        if (!d) return false;
        showDiagnosis(std::move(*d));
        status_->setText(tr("Diagnosis from %1.")
                             .arg(QString::fromStdString((doc_.study().folder / "diagnosis").string())));
        return true;
    } catch (const Error& e) {
        status_->setText(tr("The study's diagnosis could not be read: %1").arg(QString::fromStdString(e.message())));
        return false;
    }
}

int DiagnosisPage::startDiagnosis() {
    if (!doc_.isOpen() || job_ != 0) return 0;
    DiagnosisOptions options = options_;
    const Study study = doc_.study();
    if (!customSetup_) {
        const auto optimum = study.folder / "calibration" / "optimum.json";
        try {
            options.gapMap.parameters = sim::readParameterSetFile(optimum);
        } catch (const Error& e) {
            status_->setText(tr("Cannot run: no calibrated model (%1). Calibrate the study first.")
                                 .arg(QString::fromStdString(e.message())));
            return 0;
        }
    }
    options.gapMap.preset = preset_->currentText().toStdString();
    const fitting::SimulatorFactory factory = factory_;
    auto out = std::make_shared<std::optional<nlohmann::json>>();
    run_->setEnabled(false);
    preset_->setEnabled(false);
    status_->setText(tr("Diagnosis running (preset %1); progress and cancel in the job dock.")
                         .arg(QString::fromStdString(options.gapMap.preset)));
    job_ = jobs_.start(
        tr("Diagnosis (%1)").arg(QString::fromStdString(options.gapMap.preset)),
        [study, options, factory, out](Feedback& fb) {
            std::unique_ptr<Simulator> sim = factory();
            const DiagnosisResult r = runDiagnosis(study, *sim, factory, options, fb);
            fb.throwIfCancelled();  // a cancelled run writes nothing: earlier files stay as they were
            writeDiagnosis(r, study.folder / "diagnosis");
            *out = r.toJson();
        },
        [this, out] {
            if (*out) {
                showDiagnosis(std::move(**out));
                status_->setText(tr("Diagnosis finished and written to the study's diagnosis/ folder."));
            }
        },
        [this](const QString& error) { status_->setText(tr("Diagnosis failed: %1").arg(error)); });
    return job_;
}

void DiagnosisPage::showDiagnosis(nlohmann::json d) {
    diagnosis_ = std::move(d);
    const nlohmann::json& r = *diagnosis_;
    verdict_->setText(tr("Verdict: %1").arg(QString::fromStdString(r.value("verdict", std::string("none")))));
    heatMapItems_ = drawGapHeatMap(*heatMap_, r.value("gap_map", nlohmann::json::object()), "Gap map");
    fillTable(*ranking_, diagnosisRankingTable(r));
    fillTable(*limits_, diagnosisLimitsTable(r));
    shrinkItems_ = drawShrinkFigure(*shrinkPlot_, r, "Held-out shrink");
    fillTable(*shrink_, diagnosisShrinkTable(r));
    shrinkText_->setText(QString::fromStdString(diagnosisShrinkSentence(r)));
    {
        const QSignalBlocker quiet(curvePick_);  // one draw below, not one per item
        curvePick_->clear();
        for (const auto& e : r.value("held_out_curves", nlohmann::json::array()))
            curvePick_->addItem(QString::fromStdString(heldOutCurveLabel(e)));
    }
    showHeldOutCurve(curvePick_->count() > 0 ? 0 : -1);
    std::string text = "verdict: " + r.value("verdict", std::string("none")) + "\n" +
                       r.value("ranking_method", std::string()) + "\n";
    for (const auto& w : r.value("warnings", nlohmann::json::array())) text += "warning: " + w.get<std::string>() + "\n";
    summary_->setPlainText(QString::fromStdString(text));
}

void DiagnosisPage::showHeldOutCurve(int index) {
    const nlohmann::json curves =
        diagnosis_ ? diagnosis_->value("held_out_curves", nlohmann::json::array()) : nlohmann::json::array();
    const bool valid = curves.is_array() && index >= 0 && static_cast<std::size_t>(index) < curves.size();
    curveItems_ = drawHeldOutCurves(*curvesPlot_, valid ? curves[static_cast<std::size_t>(index)] : nlohmann::json::object());
}

}  // namespace petiolab::app
