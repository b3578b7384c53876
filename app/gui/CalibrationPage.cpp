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

#include "app/gui/CalibrationSetupPanel.h"
#include "app/gui/JobManager.h"
#include "app/gui/StudyDocument.h"
#include "app/gui/TableFill.h"
#include "app/report/CalibrationTables.h"
#include "app/report/OverlayFigure.h"
#include "core/Error.h"
#include "fitting/doe/CentralComposite.h"
#include "fitting/doe/TwoLevelFactorial.h"
#include "sim/DemSimulator.h"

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
      preset_(new QComboBox), stage_(new QComboBox), target_(new QComboBox), xFactor_(new QComboBox),
      yFactor_(new QComboBox),
      tabs_(new QTabWidget), pareto_(new QCustomPlot), surface_(new QCustomPlot), overlayBox_(new QWidget),
      overlayLayout_(new QVBoxLayout(overlayBox_)), summary_(new QPlainTextEdit),
      setupPanel_(new CalibrationSetupPanel) {
    setObjectName("CalibrationPage");
    status_->setObjectName("calibrationStatus");
    status_->setWordWrap(true);
    run_->setObjectName("runCalibration");
    preset_->setObjectName("calibrationPreset");
    preset_->addItems({"coarse", "default", "fine"});  // coarse: minutes on a laptop
    stage_->setObjectName("calibrationStage");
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
    bar->addWidget(new QLabel(tr("Stage:")));
    bar->addWidget(stage_);
    bar->addWidget(new QLabel(tr("Target:")));
    bar->addWidget(target_, 1);

    auto* designs = new QTabWidget;
    designs->addTab(addTable("screening"), tr("Screening"));
    designs->addTab(column({addTable("steepest"), addTable("steepest_path")}), tr("Steepest path"));
    designs->addTab(addTable("ccd"), tr("Central composite"));
    designs->addTab(addTable("confirmation"), tr("Stage confirmation"));
    designs->addTab(addTable("final_confirmation"), tr("Confirmation of every target"));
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
    tabs_->addTab(setupPanel_, tr("Setup"));
    tabs_->addTab(designs, tr("Designs"));
    tabs_->addTab(anova, tr("ANOVA"));
    tabs_->addTab(pareto_, tr("Pareto chart"));
    tabs_->addTab(surfacePage, tr("Response surface"));
    tabs_->addTab(column({addTable("validation"), addTable("targets"), addTable("optimum"), addTable("solutions")}),
                  tr("Optimum && validation"));
    tabs_->addTab(column({addTable("identifiability"), addTable("curve_shape"), addTable("start")}),
                  tr("Identifiability, shape && start"));
    tabs_->addTab(overlayScroll, tr("Overlays"));
    tabs_->addTab(summary_, tr("Summary"));

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(bar);
    layout->addWidget(status_);
    layout->addWidget(tabs_, 1);

    connect(run_, &QPushButton::clicked, this, [this] { startCalibration(); });
    connect(stage_, &QComboBox::currentIndexChanged, this, [this] { showStage(); });
    connect(target_, &QComboBox::currentIndexChanged, this, [this] { redrawFigures(); });
    connect(xFactor_, &QComboBox::currentIndexChanged, this, [this] { redrawSurface(); });
    connect(yFactor_, &QComboBox::currentIndexChanged, this, [this] { redrawSurface(); });
    connect(&doc_, &StudyDocument::studyOpened, this, &CalibrationPage::onStudyOpened);
    // The targets to choose from are the study's: offered once its analysis is in.
    connect(&doc_, &StudyDocument::analysisChanged, this, [this] {
        if (const auto a = doc_.analysis()) setupPanel_->offerStudy(*a);
    });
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
    // Before any results: the path `petiolab calibrate` takes by default. The
    // stiffness stage screens S_n, S_t and the contact modulus with a 2^3
    // factorial and fits a 3-factor CCD (6 centre points); the ranges come
    // from the study's own moduli (x/÷ 1.5 around the start), so they are
    // shown coded until a run has seen the data.
    fitting::Design screening = fitting::twoLevelFactorial({3, 0, {}, 0, 0});
    screening.setFactors({"S_n (coded, log)", "S_t (coded, log)", "G_contact (coded, log)"}, {-1, -1, -1}, {1, 1, 1});
    fillTable(*tables_["screening"], plannedDesignTable(screening, {"–", "–", "–"}));
    fitting::CentralCompositeParams cc;
    cc.factors = 3;
    cc.centerPoints = 6;
    fitting::Design ccd = fitting::centralComposite(cc);
    ccd.setFactors({"S_n (coded, log)", "S_t (coded, log)", "G_contact (coded, log)"}, {-1, -1, -1}, {1, 1, 1});
    fillTable(*tables_["ccd"], plannedDesignTable(ccd, {"–", "–", "–"}));
    for (const auto& [name, t] : tables_)
        if (name != "screening" && name != "ccd") fillTable(*t, ReportTable{});
    summary_->clear();
    {
        const QSignalBlocker b(stage_);
        stage_->clear();
    }
    target_->clear();
    status_->setText(tr("Planned designs of the stiffness stage (coded: its ranges come from the study's own moduli, "
                        "x/÷ 1.5 around the start; then a strength stage fits the bond strengths). Run the "
                        "calibration (or `petiolab calibrate STUDY`) to see every stage's designs with their results, "
                        "the ANOVAs, the Pareto chart, the response surface, the identifiability and the validation."));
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

CalibrationSetup CalibrationPage::setup() const {
    CalibrationSetup s = setupPanel_->setup();
    s.preset = preset_->currentText().toStdString();
    return s;
}

int CalibrationPage::startCalibration() {
    if (!doc_.isOpen() || job_ != 0) return 0;
    CalibrationWorkflowOptions options;
    try {
        // The CLI's checks and conversions (calibrationOptions), on the Setup
        // tab's fields; a stand-in setup keeps its own parameters and pool.
        if (!customSetup_) {
            options = calibrationOptions(setup());
        } else {
            CalibrationSetup s = setup();
            s.jobs = options_.jobs;
            s.seed = options_.seed;
            s.replicates = options_.replicates;
            s.identifiability = options_.identifiability;
            options = calibrationOptions(s, options_.base);
        }
    } catch (const Error& e) {
        status_->setText(tr("Cannot run: %1").arg(QString::fromStdString(e.message())));
        return 0;
    }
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
    if (const CalibrationStageTable* c = res.stage("confirmation"))
        fillTable(*tables_["final_confirmation"], calibrationStageTable(*c, "Every target at the optimum"));
    fillTable(*tables_["validation"], validationTable(res));
    fillTable(*tables_["targets"], confirmationTable(res));
    fillTable(*tables_["optimum"], optimumTable(res));
    fillTable(*tables_["identifiability"], identifiabilityTable(res));
    fillTable(*tables_["curve_shape"], curveShapeTable(res));
    fillTable(*tables_["start"], startTable(res));
    summary_->setPlainText(QString::fromStdString(res.summary));
    {
        const QString keep = stage_->currentText();
        const QSignalBlocker b(stage_);
        stage_->clear();
        for (const auto& n : res.stageNames()) stage_->addItem(QString::fromStdString(n));
        if (const int i = stage_->findText(keep); i >= 0) stage_->setCurrentIndex(i);
    }
    showStage();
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
    status_->setText(tr("Calibration results from %1.")
                         .arg(res.folder.empty() ? tr("the run just finished") : QString::fromStdString(res.folder.string())));
}

void CalibrationPage::showStage() {
    if (!results_) return;
    const CalibrationResults& res = *results_;
    const std::string stage = stage_->currentText().toStdString();
    static const std::map<std::string, std::string> titles{{"screening", "Screening runs"},
                                                           {"steepest", "Steepest path runs"},
                                                           {"ccd", "CCD runs"},
                                                           {"confirmation", "Confirmation run"}};
    for (const auto& [design, title] : titles) {
        const CalibrationStageTable* t = res.stage(stage + "_" + design);
        fillTable(*tables_[design], t ? calibrationStageTable(*t, title + " (" + stage + " stage)") : ReportTable{});
    }
    fillTable(*tables_["steepest_path"], steepestPathTable(res, stage));
    fillTable(*tables_["solutions"], solutionsTable(res, stage));
    const QString keep = target_->currentText();
    {
        const QSignalBlocker b1(target_), b2(xFactor_), b3(yFactor_);
        target_->clear();
        for (const auto& id : res.targetIds(stage)) target_->addItem(QString::fromStdString(id));
        if (const int i = target_->findText(keep); i >= 0) target_->setCurrentIndex(i);
        xFactor_->clear();
        yFactor_->clear();
        for (const auto& c : res.stageJson(stage).value("ccd_coding", nlohmann::json::array())) {
            xFactor_->addItem(QString::fromStdString(c.value("name", "")));
            yFactor_->addItem(QString::fromStdString(c.value("name", "")));
        }
        xFactor_->setCurrentIndex(0);
        yFactor_->setCurrentIndex(yFactor_->count() > 1 ? 1 : 0);
    }
    redrawFigures();
}

void CalibrationPage::redrawFigures() {
    if (!results_) return;
    const std::string stage = stage_->currentText().toStdString();
    const std::string id = target_->currentText().toStdString();
    fillTable(*tables_["anova_screening"], calibrationAnovaTable(*results_, stage, "screening", id));
    fillTable(*tables_["coef_screening"], calibrationCoefficientTable(*results_, stage, "screening", id));
    fillTable(*tables_["lenth"], lenthTable(*results_, stage, id));
    fillTable(*tables_["anova_ccd"], calibrationAnovaTable(*results_, stage, "ccd", id));
    fillTable(*tables_["coef_ccd"], calibrationCoefficientTable(*results_, stage, "ccd", id));
    paretoItems_ = drawParetoChart(*pareto_, results_->lenth(stage, id), results_->significantFactors(stage),
                                   "Screening effects, " + id + " (" + stage + " stage)");
    redrawSurface();
}

void CalibrationPage::redrawSurface() {
    if (!results_) return;
    const std::string stage = stage_->currentText().toStdString();
    const std::string id = target_->currentText().toStdString();
    surfaceItems_ = drawResponseSurface(*surface_, *results_, stage, id, xFactor_->currentIndex(), yFactor_->currentIndex());
}

}  // namespace petiolab::app
