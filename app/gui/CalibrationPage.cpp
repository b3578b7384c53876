#include "app/gui/CalibrationPage.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include "app/gui/JobManager.h"
#include "app/gui/StudyDocument.h"
#include "app/gui/TableFill.h"
#include "app/report/CalibrationTables.h"
#include "app/report/OverlayFigure.h"
#include "core/Error.h"
#include "fitting/doe/CentralComposite.h"
#include "fitting/doe/PlackettBurman.h"
#include "sim/DemSimulator.h"
#include "sim/ModelParameters.h"

namespace petiolab::app {

namespace {

ReportTable plannedDesignTable(const fitting::Design& d, const std::vector<std::string>& units) {
    ReportTable t;
    t.headers = {"std order", "run order", "type"};
    for (int f = 0; f < d.factorCount(); ++f)
        t.headers.push_back(d.factors[static_cast<std::size_t>(f)].name + " (" + units[static_cast<std::size_t>(f)] + ")");
    const Eigen::MatrixXd actual = d.actual();
    for (int r = 0; r < d.runs(); ++r) {
        std::vector<std::string> row{std::to_string(r + 1), std::to_string(d.runOrder[static_cast<std::size_t>(r)]),
                                     toString(d.pointTypes[static_cast<std::size_t>(r)])};
        for (int f = 0; f < d.factorCount(); ++f) row.push_back(formatNumber(actual(r, f), 4));
        t.rows.push_back(std::move(row));
    }
    return t;
}

QWidget* column(std::initializer_list<QWidget*> widgets) {
    auto* w = new QWidget;
    auto* l = new QVBoxLayout(w);
    for (QWidget* x : widgets) l->addWidget(x, 1);
    return w;
}

}  // namespace

CalibrationPage::CalibrationPage(StudyDocument& doc, JobManager& jobs, QWidget* parent)
    : QWidget(parent), doc_(doc), jobs_(jobs), status_(new QLabel), run_(new QPushButton(tr("Run calibration"))),
      preset_(new QComboBox), target_(new QComboBox), xFactor_(new QComboBox), yFactor_(new QComboBox),
      tabs_(new QTabWidget), pareto_(new QCustomPlot), surface_(new QCustomPlot), overlayBox_(new QWidget),
      overlayLayout_(new QVBoxLayout(overlayBox_)), summary_(new QPlainTextEdit) {
    setObjectName("CalibrationPage");
    status_->setObjectName("calibrationStatus");
    status_->setWordWrap(true);
    run_->setObjectName("runCalibration");
    preset_->setObjectName("calibrationPreset");
    preset_->addItems({"coarse", "default", "fine"});  // coarse: minutes on a laptop
    target_->setObjectName("calibrationTarget");
    xFactor_->setObjectName("surfaceX");
    yFactor_->setObjectName("surfaceY");
    pareto_->setObjectName("paretoPlot");
    surface_->setObjectName("surfacePlot");
    summary_->setReadOnly(true);
    summary_->setObjectName("calibrationSummary");

    // Default run setup: what `petiolab calibrate STUDY` does with no options.
    factory_ = [] { return std::make_unique<sim::DemSimulator>(); };

    auto* bar = new QHBoxLayout;
    bar->addWidget(run_);
    bar->addWidget(new QLabel(tr("Resolution preset:")));
    bar->addWidget(preset_);
    bar->addSpacing(20);
    bar->addWidget(new QLabel(tr("Target:")));
    bar->addWidget(target_, 1);

    auto* designs = new QTabWidget;
    designs->addTab(addTable("screening"), tr("Screening (Plackett-Burman)"));
    designs->addTab(addTable("steepest"), tr("Steepest path"));
    designs->addTab(addTable("ccd"), tr("Central composite"));
    designs->addTab(addTable("confirmation"), tr("Confirmation"));
    designs->addTab(addTable("strength"), tr("Strength stage"));
    designs->addTab(addTable("strength_confirmation"), tr("Strength confirmation"));
    auto* anova = new QTabWidget;
    anova->addTab(column({addTable("anova_screening"), addTable("coef_screening")}), tr("Screening ANOVA"));
    anova->addTab(addTable("lenth"), tr("Screening effects (Lenth)"));
    anova->addTab(column({addTable("anova_ccd"), addTable("coef_ccd")}), tr("CCD ANOVA"));
    auto* surfacePage = new QWidget;
    {
        auto* l = new QVBoxLayout(surfacePage);
        auto* row = new QHBoxLayout;
        row->addWidget(new QLabel(tr("x:")));
        row->addWidget(xFactor_, 1);
        row->addWidget(new QLabel(tr("y:")));
        row->addWidget(yFactor_, 1);
        l->addLayout(row);
        l->addWidget(surface_, 1);
    }
    auto* overlayScroll = new QScrollArea;
    overlayScroll->setWidget(overlayBox_);
    overlayScroll->setWidgetResizable(true);
    tabs_->addTab(designs, tr("Designs"));
    tabs_->addTab(anova, tr("ANOVA"));
    tabs_->addTab(pareto_, tr("Pareto chart"));
    tabs_->addTab(surfacePage, tr("Response surface"));
    tabs_->addTab(column({addTable("validation"), addTable("targets"), addTable("optimum"), addTable("solutions")}),
                  tr("Optimum && validation"));
    tabs_->addTab(overlayScroll, tr("Overlays"));
    tabs_->addTab(summary_, tr("Summary"));

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(bar);
    layout->addWidget(status_);
    layout->addWidget(tabs_, 1);

    connect(run_, &QPushButton::clicked, this, [this] { startCalibration(); });
    connect(target_, &QComboBox::currentIndexChanged, this, [this] { redrawFigures(); });
    connect(xFactor_, &QComboBox::currentIndexChanged, this, [this] { redrawSurface(); });
    connect(yFactor_, &QComboBox::currentIndexChanged, this, [this] { redrawSurface(); });
    connect(&doc_, &StudyDocument::studyOpened, this, &CalibrationPage::onStudyOpened);
    connect(&jobs_, &JobManager::jobFinished, this, [this](int id) {
        if (id != job_) return;
        job_ = 0;
        run_->setEnabled(true);
        preset_->setEnabled(true);
        const JobManager::Job* j = jobs_.job(id);
        if (j && j->state == JobManager::State::Cancelled)
            status_->setText(results_ ? tr("Calibration cancelled; the results shown are the earlier ones, unchanged.")
                                      : tr("Calibration cancelled; no results were written."));
    });
    showPlannedDesigns();
}

QTableWidget* CalibrationPage::addTable(const std::string& name) {
    auto* t = new QTableWidget;
    t->setObjectName(QString::fromStdString(name + "Table"));
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    tables_[name] = t;
    return t;
}

void CalibrationPage::setRunSetup(fitting::SimulatorFactory factory, CalibrationWorkflowOptions options) {
    factory_ = std::move(factory);
    options_ = std::move(options);
    customSetup_ = true;
}

void CalibrationPage::onStudyOpened() {
    results_.reset();
    showPlannedDesigns();
    loadResultsFromStudy();
}

void CalibrationPage::showPlannedDesigns() {
    // Before any results: the study's design path (Zhang et al. 2025, Table 3
    // ranges), the 12-run Plackett-Burman screening of the five bond factors
    // and the 3-factor CCD with 6 centre points over the ones they found.
    fitting::PlackettBurmanParams pb;
    pb.runs = 12;
    pb.factors = 5;
    fitting::Design screening = fitting::plackettBurman(pb);
    screening.setFactors({"X1 normal stiffness", "X2 shear stiffness", "X3 normal strength", "X4 shear strength",
                          "X5 bonded disk scale"},
                         {1.0e9, 2.5e9, 1e11, 5e10, 1.0}, {5.0e9, 7.5e9, 2e11, 1e11, 1.5});
    fillTable(*tables_["screening"], plannedDesignTable(screening, {"N/m³", "N/m³", "Pa", "Pa", "–"}));
    fitting::CentralCompositeParams cc;
    cc.factors = 3;
    cc.centerPoints = 6;
    fitting::Design ccd = fitting::centralComposite(cc);
    ccd.setFactors({"X1 normal stiffness", "X2 shear stiffness", "X5 bonded disk scale"}, {1.0e9, 2.5e9, 1.0},
                   {5.0e9, 7.5e9, 1.5});
    fillTable(*tables_["ccd"], plannedDesignTable(ccd, {"N/m³", "N/m³", "–"}));
    for (const auto& [name, t] : tables_)
        if (name != "screening" && name != "ccd") fillTable(*t, ReportTable{});
    summary_->clear();
    target_->clear();
    status_->setText(tr("Planned designs of the study's calibration path (factor ranges from Zhang et al. 2025, "
                        "Table 3). Run the calibration (or `petiolab calibrate STUDY`) to see the designs with their "
                        "results, the ANOVAs, the Pareto chart, the response surface and the validation."));
}

bool CalibrationPage::loadResultsFromStudy() {
    if (!doc_.isOpen()) return false;
    const auto folder = calibrationFolderOf(doc_.study());
    if (!folder) return false;
    try {
        CalibrationResults r = loadCalibrationResults(*folder);
        attachOverlaysFromCache(r, doc_.study());
        showResults(std::move(r));
        return true;
    } catch (const Error& e) {
        status_->setText(tr("The study's calibration results could not be read: %1").arg(QString::fromStdString(e.message())));
        return false;
    }
}

int CalibrationPage::startCalibration() {
    if (!doc_.isOpen() || job_ != 0) return 0;
    CalibrationWorkflowOptions options = options_;
    if (!customSetup_) {
        try {
            options.base = sim::loadPreset("study-calibrated");  // the CLI's --base default
        } catch (const Error& e) {
            status_->setText(tr("Cannot run: %1").arg(QString::fromStdString(e.message())));
            return 0;
        }
    }
    options.preset = preset_->currentText().toStdString();
    const Study study = doc_.study();
    const fitting::SimulatorFactory factory = factory_;
    auto out = std::make_shared<std::optional<CalibrationResults>>();
    run_->setEnabled(false);
    preset_->setEnabled(false);
    status_->setText(tr("Calibration running (preset %1); progress and cancel in the job dock.")
                         .arg(QString::fromStdString(options.preset)));
    job_ = jobs_.start(
        tr("Calibration (%1)").arg(QString::fromStdString(options.preset)),
        [study, options, factory, out](Feedback& fb) {
            std::unique_ptr<Simulator> sim = factory();
            const CalibrationWorkflowResult r = runCalibration(study, *sim, factory, options, fb);
            fb.throwIfCancelled();  // a cancelled run writes nothing: earlier files stay as they were
            const auto folder = study.folder / "calibration";
            writeCalibration(r, folder);
            CalibrationResults loaded = loadCalibrationResults(folder);
            attachOverlaysFromCache(loaded, study);
            *out = std::move(loaded);
        },
        [this, out] {
            if (*out) showResults(std::move(**out));
        },
        [this](const QString& error) { status_->setText(tr("Calibration failed: %1").arg(error)); });
    return job_;
}

void CalibrationPage::showResults(CalibrationResults r) {
    results_ = std::move(r);
    const CalibrationResults& res = *results_;
    static const std::map<std::string, std::string> titles{
        {"screening", "Screening runs"}, {"steepest", "Steepest path runs"}, {"ccd", "CCD runs"},
        {"confirmation", "Confirmation run"}, {"strength", "Strength stage runs"},
        {"strength_confirmation", "Strength confirmation run"}};
    fillTable(*tables_["strength"], ReportTable{});
    fillTable(*tables_["strength_confirmation"], ReportTable{});
    for (const auto& s : res.stages)
        if (tables_.count(s.name) && titles.count(s.name)) fillTable(*tables_[s.name], calibrationStageTable(s, titles.at(s.name)));
    fillTable(*tables_["validation"], validationTable(res));
    fillTable(*tables_["targets"], confirmationTable(res));
    fillTable(*tables_["optimum"], optimumTable(res));
    fillTable(*tables_["solutions"], solutionsTable(res));
    summary_->setPlainText(QString::fromStdString(res.summary));

    const QString keep = target_->currentText();
    {
        const QSignalBlocker b1(target_), b2(xFactor_), b3(yFactor_);
        target_->clear();
        for (const auto& id : res.targetIds()) target_->addItem(QString::fromStdString(id));
        if (const int i = target_->findText(keep); i >= 0) target_->setCurrentIndex(i);
        xFactor_->clear();
        yFactor_->clear();
        for (const auto& c : res.json.value("ccd_coding", nlohmann::json::array())) {
            xFactor_->addItem(QString::fromStdString(c.value("name", "")));
            yFactor_->addItem(QString::fromStdString(c.value("name", "")));
        }
        xFactor_->setCurrentIndex(0);
        yFactor_->setCurrentIndex(yFactor_->count() > 1 ? 1 : 0);
    }
    // Overlay plots: one per overlay, rebuilt.
    for (QCustomPlot* p : overlays_) p->deleteLater();
    overlays_.clear();
    for (const auto& o : res.overlays) {
        auto* p = new QCustomPlot;
        p->setMinimumHeight(280);
        drawOverlayFigure(*p, o);
        overlayLayout_->addWidget(p);
        overlays_.push_back(p);
    }
    if (res.overlays.empty()) {
        auto* p = new QCustomPlot;  // an empty plot saying why, so the tab is never blank
        auto* t = new QCPItemText(p);
        t->position->setType(QCPItemPosition::ptAxisRectRatio);
        t->position->setCoords(0.5, 0.5);
        t->setText(tr("No simulated curves at the optimum in the run cache: no overlays."));
        p->setMinimumHeight(200);
        overlayLayout_->addWidget(p);
        overlays_.push_back(p);
    }
    redrawFigures();
    status_->setText(tr("Calibration results from %1.")
                         .arg(res.folder.empty() ? tr("the run just finished") : QString::fromStdString(res.folder.string())));
}

void CalibrationPage::redrawFigures() {
    if (!results_) return;
    const std::string id = target_->currentText().toStdString();
    fillTable(*tables_["anova_screening"], calibrationAnovaTable(*results_, "screening", id));
    fillTable(*tables_["coef_screening"], calibrationCoefficientTable(*results_, "screening", id));
    fillTable(*tables_["lenth"], lenthTable(*results_, id));
    fillTable(*tables_["anova_ccd"], calibrationAnovaTable(*results_, "ccd", id));
    fillTable(*tables_["coef_ccd"], calibrationCoefficientTable(*results_, "ccd", id));
    paretoItems_ = drawParetoChart(*pareto_, results_->lenth(id), results_->significantFactors(), "Screening effects, " + id);
    redrawSurface();
}

void CalibrationPage::redrawSurface() {
    if (!results_) return;
    const std::string id = target_->currentText().toStdString();
    surfaceItems_ = drawResponseSurface(*surface_, *results_, id, xFactor_->currentIndex(), yFactor_->currentIndex());
}

}  // namespace petiolab::app
