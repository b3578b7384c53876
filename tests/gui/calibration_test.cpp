// The Calibration page and the calibration part of the report, on a
// calibration/ folder written by the real workflow (app::runCalibration +
// writeCalibration, what `petiolab calibrate` runs) over the bundled sample
// study, with an analytic stand-in for the DEM simulator
// (CalibrationStandIn.h: beam and shaft theory on moduli and strengths that
// follow from the bond parameters by fixed laws) so no DEM run is needed.
// Reference values:
//  - the files the CLI writes (summary.txt, validation.csv, the stage CSVs),
//    parsed here independently of the page's parser;
//  - fitting's own Lenth analysis (Lenth 1989) and least-squares fit
//    recomputed here from the stage CSVs;
//  - the stand-in's laws, worked by hand: the effective-property map must
//    find them, and the screening effects follow from them.
#include <QtTest>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <fstream>
#include <optional>
#include <qcustomplot.h>

#include "CalibrationStandIn.h"
#include "GuiTestStudy.h"
#include "app/gui/CalibrationPage.h"
#include "app/gui/CalibrationSetupPanel.h"
#include "app/gui/CurvesPage.h"
#include "app/gui/JobManager.h"
#include "app/gui/MainWindow.h"
#include "app/gui/StudyDocument.h"
#include "app/report/CalibrationResults.h"
#include "app/report/CalibrationTables.h"
#include "app/report/QuadraticSurface.h"
#include "app/report/ReportBuilder.h"
#include "app/report/ReportExport.h"
#include "app/workflow/calibration/CalibrationSetup.h"
#include "app/workflow/calibration/CalibrationWorkflow.h"
#include "core/AtomicFile.h"
#include "core/StudyIO.h"
#include "fitting/doe/LenthAnalysis.h"
#include "fitting/doe/RegressionFit.h"
#include "sim/DemSimulator.h"

using namespace petiolab;
using namespace petiolab::app;
using namespace petiolab::guitest;
namespace fs = std::filesystem;

namespace {

CalibrationWorkflowOptions standInOptions(std::uint64_t seed = 1) {
    CalibrationWorkflowOptions o;  // the CLI's default targets and held-out tests
    o.base.name = "stand-in base";
    for (const auto& f : fitting::studyBondFactors(sim::DemSimulator().parameterSpecs())) o.base.values[f.name] = f.mid();
    o.jobs = 2;
    o.seed = seed;
    return o;
}

fitting::SimulatorFactory standInFactory(bool block = false) {
    return [block] { return std::make_unique<CalibrationStandIn>(block); };
}

// The sample study copied under the build folder, with a calibration/ folder
// written by the workflow on the stand-in; returns the result in memory too.
CalibrationWorkflowResult calibrateStudy(const fs::path& dir) {
    fs::remove_all(dir);
    fs::copy(sampleStudy(), dir, fs::copy_options::recursive);
    fs::remove_all(dir / "calibration");
    const Study study = loadStudy(dir, true);
    CalibrationStandIn sim;
    NullFeedback quiet;
    CalibrationWorkflowResult r = runCalibration(study, sim, standInFactory(), standInOptions(), quiet);
    writeCalibration(r, dir / "calibration");
    return r;
}

struct Csv {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    int col(const std::string& n) const {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == n) return static_cast<int>(i);
        return -1;
    }
};

// An independent CSV reader (no quoting in these files).
Csv readCsv(const fs::path& file) {
    Csv c;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string cell;
        std::stringstream ss(line);
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.emplace_back();
        if (c.header.empty()) c.header = cells;
        else c.rows.push_back(cells);
    }
    return c;
}

std::string g(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

int headerColumn(const QTableWidget& t, const QString& header) {
    for (int c = 0; c < t.columnCount(); ++c)
        if (t.horizontalHeaderItem(c) && t.horizontalHeaderItem(c)->text() == header) return c;
    return -1;
}

QString cell(const QTableWidget& t, int row, const QString& header) {
    const int c = headerColumn(t, header);
    return c >= 0 && t.item(row, c) ? t.item(row, c)->text() : QString("<missing %1>").arg(header);
}

int rowOf(const QTableWidget& t, const QString& firstCell, const QString& secondCell = QString()) {
    for (int r = 0; r < t.rowCount(); ++r)
        if (t.item(r, 0) && t.item(r, 0)->text() == firstCell &&
            (secondCell.isEmpty() || (t.item(r, 1) && t.item(r, 1)->text() == secondCell)))
            return r;
    return -1;
}

std::unique_ptr<MainWindow> makeWindow() {
    auto w = std::make_unique<MainWindow>();
    w->setInteractive(false);
    w->unsavedPolicy = [] { return MainWindow::SaveChoice::Discard; };
    w->recoveryPolicy = [] { return false; };
    w->resize(1400, 900);
    w->show();
    return w;
}

Eigen::MatrixXd codedColumns(const Csv& c, const std::vector<std::string>& names) {
    Eigen::MatrixXd X(static_cast<int>(c.rows.size()), static_cast<int>(names.size()));
    for (int i = 0; i < X.rows(); ++i)
        for (int j = 0; j < X.cols(); ++j)
            X(i, j) = std::stod(c.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(c.col(names[static_cast<std::size_t>(j)] + "_coded"))]);
    return X;
}

Eigen::VectorXd column(const Csv& c, const std::string& name) {
    Eigen::VectorXd y(static_cast<int>(c.rows.size()));
    for (int i = 0; i < y.size(); ++i) y(i) = std::stod(c.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(c.col(name))]);
    return y;
}

}  // namespace

class CalibrationPageTest : public QObject {
    Q_OBJECT
    fs::path study_;
    std::optional<CalibrationWorkflowResult> result_;
    std::unique_ptr<MainWindow> window_;  // one window on study_, shared by the read-only tests

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("PetioLabTest");
        QCoreApplication::setApplicationName("petiolab-gui-calibration-test");
        study_ = testRoot() / "calib-study";
        result_ = calibrateStudy(study_);
        QVERIFY(fs::exists(study_ / "calibration" / "calibration.json"));
        window_ = makeWindow();
        QVERIFY2(window_->openStudy(study_), qPrintable(window_->lastError()));
    }

    void cleanupTestCase() {
        window_->jobs().cancelAll();
        window_->jobs().waitForAll(30000);
        window_.reset();
    }

    // The page shows what summary.txt, validation.csv and the stage CSVs say.
    void pageShowsTheNumbersOfTheCliFiles() {
        MainWindow* w = window_.get();
        CalibrationPage* page = w->calibrationPage();
        QVERIFY2(page->results() != nullptr, qPrintable(page->statusLabel()->text()));
        const fs::path cal = study_ / "calibration";

        // Validation table against summary.txt's lines
        // "  tension.peak_force_N: measured 6.069, predicted 121.9, R_f 1.91e+03 %, R_k 0.976  | study: ..."
        const QString summary = QString::fromStdString(readFile(cal / "summary.txt"));
        QRegularExpression line(R"(^  (\w+)\.(\w+): measured ([^,]+), predicted ([^,]+), R_f (\S+) %(, R_k (\S+))?)",
                                QRegularExpression::MultilineOption);
        QTableWidget* v = page->table("validation");
        int matched = 0;
        for (auto it = line.globalMatch(summary); it.hasNext();) {
            const auto m = it.next();
            int r = -1;  // the row of this test and feature ("held out" is the first column)
            for (int k = 0; k < v->rowCount(); ++k)
                if (cell(*v, k, "test") == m.captured(1) && cell(*v, k, "feature") == m.captured(2)) r = k;
            QVERIFY2(r >= 0, qPrintable(m.captured(0)));
            QCOMPARE(cell(*v, r, "measured"), m.captured(3));
            QCOMPARE(cell(*v, r, "predicted"), m.captured(4));
            QCOMPARE(cell(*v, r, "R_f %"), m.captured(5));
            if (!m.captured(7).isEmpty()) QCOMPARE(cell(*v, r, "R_k"), m.captured(7));
            ++matched;
        }
        const Csv vcsv = readCsv(cal / "validation.csv");
        // Leave one kind out over tension, bending and torsion: each kind's slope,
        // peak and peak position predicted by the calibration on the other two.
        QCOMPARE(matched, 9);
        QCOMPARE(matched, static_cast<int>(vcsv.rows.size()));
        QCOMPARE(v->rowCount(), matched);
        auto rowOfFeature = [&](const QString& test, const QString& feature) {
            for (int k = 0; k < v->rowCount(); ++k)
                if (cell(*v, k, "test") == test && cell(*v, k, "feature") == feature) return k;
            return -1;
        };
        // The study's own errors beside ours (Zhang et al. 2025, DESIGN.md:
        // tension max force 4.46 % with R_k 0.97, max torque 8.8 %).
        QCOMPARE(cell(*v, rowOfFeature("tension", "peak_force_N"), "study R_f %"), QString("4.46"));
        QCOMPARE(cell(*v, rowOfFeature("tension", "peak_force_N"), "study R_k"), QString("0.97"));
        QCOMPARE(cell(*v, rowOfFeature("torsion", "peak_torque_Nmm"), "study R_f %"), QString("8.8"));
        // validation.csv, read independently.
        for (const auto& r : vcsv.rows) {
            const int row = rowOfFeature(QString::fromStdString(r[1]), QString::fromStdString(r[2]));
            QVERIFY(row >= 0);
            QCOMPARE(cell(*v, row, "held out").toStdString(), r[0]);
            QCOMPARE(cell(*v, row, "measured").toStdString(), g(std::stod(r[static_cast<std::size_t>(vcsv.col("measured"))]), 4));
            QCOMPARE(cell(*v, row, "R_f %").toStdString(), g(std::stod(r[static_cast<std::size_t>(vcsv.col("R_f_percent"))]), 3));
        }

        // Calibrated parameters: summary's "  name = value  95 % [lo, hi]" lines.
        QRegularExpression param(R"(^  ((?:bond|shear)_\w+) = (\S+)  95 %)", QRegularExpression::MultilineOption);
        QTableWidget* opt = page->table("optimum");
        int params = 0;
        for (auto it = param.globalMatch(summary); it.hasNext(); ++params) {
            const auto m = it.next();
            const int row = rowOf(*opt, QString::fromStdString(shortFactorName(m.captured(1).toStdString())));
            QVERIFY2(row >= 0, qPrintable(m.captured(1)));
            QCOMPARE(cell(*opt, row, "calibrated (SI)"), m.captured(2));
        }
        // S_n, S_t and the contact modulus in the stiffness stage (the sample
        // study has bending and another slope), both strengths in the strength stage.
        QCOMPARE(params, 5);
        // Confirmation: "  bending.peak_force_N: measured 7.35 (±2.2 %, n 5, weight 0.419), simulated 0.3676, R_f 95 %"
        QRegularExpression conf(R"(^  (\w+\.\w+): measured ([^ ]+) \(.*\), simulated ([^,]+), R_f (\S+) %$)",
                                QRegularExpression::MultilineOption);
        QTableWidget* targets = page->table("targets");
        int confirmed = 0;
        for (auto it = conf.globalMatch(summary); it.hasNext(); ++confirmed) {
            const auto m = it.next();
            const int row = rowOf(*targets, m.captured(1));
            QVERIFY2(row >= 0, qPrintable(m.captured(1)));
            QCOMPARE(cell(*targets, row, "measured"), m.captured(2));
            QCOMPARE(cell(*targets, row, "simulated"), m.captured(3));
            QCOMPARE(cell(*targets, row, "R_f %"), m.captured(4));
        }
        QCOMPARE(confirmed, 9);  // the joint targets: three features of three kinds

        // Every stage's designs with their results: each CSV cell by cell.
        QCOMPARE(page->stageCombo()->count(), 2);
        for (int s = 0; s < page->stageCombo()->count(); ++s) {
            page->stageCombo()->setCurrentIndex(s);
            const std::string stageName = page->stageCombo()->currentText().toStdString();
            for (const char* design : {"screening", "steepest", "ccd", "confirmation"}) {
                const Csv c = readCsv(cal / (stageName + "_" + design + ".csv"));
                QTableWidget* t = page->table(design);
                QCOMPARE(t->rowCount(), static_cast<int>(c.rows.size()));
                QCOMPARE(t->columnCount(), static_cast<int>(c.header.size()));
                // Factor columns carry the study's symbols and units (DESIGN.md, Table 3).
                const int sn = c.col("bond_normal_stiffness_N_per_m3");
                if (sn >= 0) QCOMPARE(t->horizontalHeaderItem(sn)->text(), QString("S_n (N/m³)"));
                for (std::size_t r = 0; r < c.rows.size(); ++r)
                    for (std::size_t k = 0; k < c.header.size(); ++k) {
                        const std::string expected =
                            (c.header[k] == "point" || c.header[k] == "replicate" || c.header[k] == "seed")
                                ? c.rows[r][k]
                                : g(std::stod(c.rows[r][k]), 4);
                        QCOMPARE(t->item(static_cast<int>(r), static_cast<int>(k))->text().toStdString(), expected);
                    }
            }
            // The ANOVA tables hold the rows of anova_<stage>_ccd.json for the chosen target.
            const auto anova = nlohmann::json::parse(readFile(cal / ("anova_" + stageName + "_ccd.json")));
            const std::string id = page->targetCombo()->currentText().toStdString();
            QVERIFY(anova["targets"].contains(id));
            const auto& rows = anova["targets"][id]["anova"];
            QTableWidget* a = page->table("anova_ccd");
            QCOMPARE(a->rowCount(), static_cast<int>(rows.size()));
            for (int r = 0; r < a->rowCount(); ++r) {
                QCOMPARE(cell(*a, r, "source").toStdString(), rows[static_cast<std::size_t>(r)]["source"].get<std::string>());
                QCOMPARE(cell(*a, r, "df").toStdString(), std::to_string(rows[static_cast<std::size_t>(r)]["df"].get<int>()));
                QCOMPARE(cell(*a, r, "SS").toStdString(), g(rows[static_cast<std::size_t>(r)]["ss"].get<double>(), 4));
            }
            QVERIFY(page->table("anova_screening")->rowCount() > 0);
        }
        // The stiffness stage screens a 2^3 factorial (S_n, S_t, contact modulus).
        page->stageCombo()->setCurrentText("stiffness");
        QCOMPARE(page->table("screening")->rowCount() % 8, 0);
        // The report prints the same validation table.
        const CalibrationResults fromFiles = loadCalibrationResults(cal);
        const ReportTable rt = validationTable(fromFiles);
        for (std::size_t r = 0; r < rt.rows.size(); ++r)
            for (std::size_t k = 0; k < rt.headers.size(); ++k)
                QCOMPARE(v->item(static_cast<int>(r), static_cast<int>(k))->text().toStdString(), rt.rows[r][k]);
    }

    // The effective-property map measured the stand-in's own laws (see
    // CalibrationStandIn.h): E / (S_n d) = 0.5 s^2 at s = 1.25, G / (S_n d) =
    // 0.5 s^2 S_t / S_n, the contact modulus where bending agrees with tension
    // is 1 x E, and the strength ratios 0.6 (tension), 0.5 (shear), 0.72
    // (bending); these are exact for the stand-in up to its 1 % peak noise.
    void effectivePropertyMapRecoversTheStandInsLaws() {
        const auto json = nlohmann::json::parse(readFile(study_ / "calibration" / "calibration.json"));
        const auto& m = json["effective_property_map"];
        const double s = json["optimum"]["values"]["bond_disk_scale"].get<double>();
        QCOMPARE(s, 1.25);
        for (int k = 0; k < 2; ++k) {
            const double alpha = m["alpha"][k].get<double>();
            QVERIFY(std::abs(m["E_per_Sn_d"][k].get<double>() / (0.5 * s * s) - 1.0) < 1e-9);
            QVERIFY(std::abs(m["G_per_Sn_d"][k].get<double>() / (0.5 * s * s * alpha) - 1.0) < 1e-9);
        }
        QVERIFY2(std::abs(m["contact_modulus_ratio"].get<double>() - 1.0) < 1e-6, qPrintable(QString::fromStdString(m.dump())));
        QVERIFY(std::abs(m["tensile_strength_per_bond_normal_strength"].get<double>() / 0.6 - 1.0) < 0.04);
        QVERIFY(std::abs(m["shear_strength_per_bond_shear_strength"].get<double>() / 0.5 - 1.0) < 0.04);
        QVERIFY(std::abs(m["bending_strength_per_bond_normal_strength"].get<double>() / 0.72 - 1.0) < 0.04);
        // The page's start table shows them.
        QTableWidget* start = window_->calibrationPage()->table("start");
        const int row = rowOf(*start, "packing: contact modulus / E");
        QVERIFY(row >= 0);
        QCOMPARE(cell(*start, row, "value"), QString("1"));
    }

    // The in-memory result of a run and the files it writes give one set of tables.
    void inMemoryResultMatchesTheFiles() {
        const CalibrationWorkflowResult& r = *result_;
        const Study study = loadStudy(study_, true);
        const CalibrationResults mem = calibrationResultsOf(r, r.summary);
        const CalibrationResults disk = loadCalibrationResults(study_ / "calibration");
        QCOMPARE(validationTable(mem).rows, validationTable(disk).rows);
        QCOMPARE(optimumTable(mem).rows, optimumTable(disk).rows);
        QCOMPARE(identifiabilityTable(mem).rows, identifiabilityTable(disk).rows);
        QCOMPARE(mem.stages.size(), disk.stages.size());
        for (std::size_t i = 0; i < mem.stages.size(); ++i)
            QCOMPARE(calibrationStageTable(mem.stages[i], "").rows, calibrationStageTable(disk.stages[i], "").rows);
        QCOMPARE(mem.summary, disk.summary);
        // Overlays: one per calibrated kind and one per predicted kind, the run's
        // own curves in memory, the cache's from disk.
        QCOMPARE(mem.overlays.size(), std::size_t(6));
        CalibrationResults withCurves = disk;
        attachOverlaysFromCache(withCurves, study);
        QVERIFY(withCurves.overlays.size() >= 3);
        for (const auto& d : withCurves.overlays) {
            bool found = false;
            for (const auto& o : mem.overlays)
                if (d.test == o.test && d.simulated.y.size() == o.simulated.y.size()) {
                    double peak = 0, worst = 0;
                    for (double y : o.simulated.y) peak = std::max(peak, std::abs(y));
                    for (std::size_t i = 0; i < o.simulated.y.size(); ++i)
                        worst = std::max(worst, std::abs(d.simulated.y[i] - o.simulated.y[i]));
                    found = found || worst <= 1e-6 * peak;
                    QVERIFY(!d.measured.empty());
                }
            QVERIFY2(found, d.test.c_str());
        }
    }

    // The Pareto chart: bars = |Lenth effects| sorted, ME/SME lines = fitting's
    // Lenth margins for the effects of the first screening round (the first 8
    // rows of stiffness_screening.csv, a 2^3 factorial). The stand-in's bending
    // slope is k = C a b with a = S_n^0.9, b = G_c^0.1 and no S_t in it, so over
    // the factorial the effects are e_Sn = C (a1 - a0) (b1 + b0) / 2 and
    // e_Gc = C (b1 - b0) (a1 + a0) / 2: their ratio follows from the design's
    // levels alone, and e_St = 0.
    void paretoLinesAreLenthsMargins() {
        CalibrationPage* page = window_->calibrationPage();
        const std::string target = "bending.slope_N_per_mm";
        page->stageCombo()->setCurrentText("stiffness");
        page->targetCombo()->setCurrentText(QString::fromStdString(target));
        QCOMPARE(page->targetCombo()->currentText().toStdString(), target);
        Csv c = readCsv(study_ / "calibration" / "stiffness_screening.csv");
        QVERIFY(c.rows.size() >= 8);
        c.rows.resize(8);
        const std::vector<std::string> names = {"bond_normal_stiffness_N_per_m3", "bond_shear_stiffness_N_per_m3",
                                                "shear_modulus_Pa"};
        const auto fit = fitting::RegressionFit::fit(fitting::ModelSpec::linear(names), codedColumns(c, names), column(c, target));
        const auto lenth = fitting::LenthAnalysis::ofFit(fit, {0.05});
        const ParetoItems& p = page->paretoItems();
        QVERIFY(p.me != nullptr && p.sme != nullptr);
        // The CSV prints 10 significant digits: the margins agree to about that.
        QVERIFY2(std::abs(p.me->point1->coords().y() - lenth.me) <= 1e-6 * lenth.me,
                 qPrintable(QString("%1 vs %2").arg(p.me->point1->coords().y(), 0, 'g', 17).arg(lenth.me, 0, 'g', 17)));
        QVERIFY(std::abs(p.me->point2->coords().y() - lenth.me) <= 1e-6 * lenth.me);
        QVERIFY(std::abs(p.sme->point1->coords().y() - lenth.sme) <= 1e-6 * lenth.sme);
        QCOMPARE(p.order.size(), std::size_t(3));
        for (std::size_t i = 1; i < p.magnitudes.size(); ++i) QVERIFY(p.magnitudes[i - 1] >= p.magnitudes[i]);
        QCOMPARE(p.order[0], names[0]);
        QCOMPARE(p.order[1], names[2]);
        const Eigen::VectorXd sn = column(c, names[0]), gc = column(c, names[2]);
        const double a0 = std::pow(sn.minCoeff(), 0.9), a1 = std::pow(sn.maxCoeff(), 0.9);
        const double b0 = std::pow(gc.minCoeff(), 0.1), b1 = std::pow(gc.maxCoeff(), 0.1);
        const double expectedRatio = (a1 - a0) * (b1 + b0) / ((b1 - b0) * (a1 + a0));
        QVERIFY2(std::abs(p.magnitudes[0] / p.magnitudes[1] / expectedRatio - 1.0) < 1e-4,
                 qPrintable(QString("%1 vs %2").arg(p.magnitudes[0] / p.magnitudes[1]).arg(expectedRatio)));
        QVERIFY(p.magnitudes[2] < 1e-6 * p.magnitudes[0]);
        // Bars above ME are coloured apart from the rest.
        double total = 0;
        for (double m : p.magnitudes) total += m;
        double inBars = 0;
        for (auto* b : p.bars)
            for (auto it = b->data()->begin(); it != b->data()->end(); ++it) inBars += it->value;
        QVERIFY(std::abs(inBars - total) < 1e-12 * total);
    }

    // The contour is the stage's fitted surface: at every grid node and at the optimum.
    void contourIsTheFittedSurface() {
        CalibrationPage* page = window_->calibrationPage();
        const auto json = nlohmann::json::parse(readFile(study_ / "calibration" / "calibration.json"));
        const std::string target = "tension.slope_N_per_mm";
        page->stageCombo()->setCurrentText("stiffness");
        page->targetCombo()->setCurrentText(QString::fromStdString(target));
        const nlohmann::json* stage = nullptr;
        for (const auto& st : json["stages"])
            if (st["name"] == "stiffness") stage = &st;
        QVERIFY(stage != nullptr);
        std::vector<fitting::FactorCoding> coding;
        std::vector<std::string> names;
        for (const auto& cj : (*stage)["ccd_coding"]) {
            coding.push_back({cj["name"].get<std::string>(), cj["low"].get<double>(), cj["high"].get<double>()});
            names.push_back(coding.back().name);
        }
        QVERIFY(coding.size() >= 2);
        // Refit the quadratic with fitting's least squares from the last CCD's
        // rows of stiffness_ccd.csv (one block per re-centred design), coded
        // here from the SI values: log10 for log-scale factors, then the
        // stage's ccd_coding.
        Csv c = readCsv(study_ / "calibration" / "stiffness_ccd.csv");
        const std::size_t rounds = (*stage)["ccd"]["rounds"].size();
        QVERIFY(rounds >= 1 && c.rows.size() % rounds == 0);
        const int allCcdRuns = static_cast<int>(c.rows.size());  // the figure marks every round's runs
        c.rows.erase(c.rows.begin(), c.rows.end() - static_cast<long>(c.rows.size() / rounds));
        Eigen::MatrixXd X(static_cast<int>(c.rows.size()), static_cast<int>(names.size()));
        for (int j = 0; j < X.cols(); ++j) {
            const bool logScale = (*stage)["ccd_factors"][j].value("log_scale", false);
            const Eigen::VectorXd v = column(c, names[static_cast<std::size_t>(j)]);
            for (int i = 0; i < X.rows(); ++i)
                X(i, j) = coding[static_cast<std::size_t>(j)].toCoded(logScale ? std::log10(v(i)) : v(i));
        }
        const auto fit = fitting::RegressionFit::fit(fitting::ModelSpec::quadratic(names), X, column(c, target));
        const auto coded = (*stage)["solutions"]["solutions"][0]["coded"].get<std::vector<double>>();
        Eigen::VectorXd opt(static_cast<int>(coded.size()));
        for (int i = 0; i < opt.size(); ++i) opt(i) = coded[static_cast<std::size_t>(i)];
        const double atOptimum = fit.predict(opt), scale = std::abs(atOptimum);
        // Log-coded factors are shown in log10 of their SI value (the coding's units).
        for (int xf = 0; xf < static_cast<int>(coding.size()); ++xf)
            for (int yf = 0; yf < static_cast<int>(coding.size()); ++yf) {
                if (xf == yf) continue;
                page->surfaceXCombo()->setCurrentIndex(xf);
                page->surfaceYCombo()->setCurrentIndex(yf);
                const ResponseSurfaceItems& s = page->surfaceItems();
                QVERIFY2(s.error.empty(), s.error.c_str());
                QCOMPARE(s.xFactor, xf);
                QCOMPARE(s.yFactor, yf);
                QVERIFY(std::abs(s.optimumX - coding[static_cast<std::size_t>(xf)].toActual(opt(xf))) <=
                        1e-12 * std::abs(s.optimumX));
                QCPColorMapData* d = s.map->data();
                for (int i = 0; i < d->keySize(); i += 20)
                    for (int j = 0; j < d->valueSize(); j += 20) {
                        double key, value;
                        d->cellToCoord(i, j, &key, &value);
                        Eigen::VectorXd x = opt;
                        x(xf) = coding[static_cast<std::size_t>(xf)].toCoded(key);
                        x(yf) = coding[static_cast<std::size_t>(yf)].toCoded(value);
                        QVERIFY(std::abs(d->cell(i, j) - fit.predict(x)) < 1e-6 * scale);  // CSV: 10 digits
                    }
                const double cellX = d->keyRange().size() / (d->keySize() - 1), cellY = d->valueRange().size() / (d->valueSize() - 1);
                const Eigen::VectorXd grad = fit.gradient(opt);
                const double slack = 0.5 * (std::abs(grad(xf)) * cellX / coding[static_cast<std::size_t>(xf)].halfRange() +
                                            std::abs(grad(yf)) * cellY / coding[static_cast<std::size_t>(yf)].halfRange()) +
                                     1e-6 * scale;
                const double mapped = d->data(s.optimumX, s.optimumY);
                QVERIFY2(std::abs(mapped - atOptimum) <= slack,
                         qPrintable(QString("%1 vs %2 (slack %3)").arg(mapped).arg(atOptimum).arg(slack)));
                QCOMPARE(s.designPoints->dataCount(), allCcdRuns);
            }
    }

    // Cancel a run in flight: the page keeps its results, nothing on disk
    // changes, and the page runs again afterwards.
    void cancelledRunKeepsEarlierResults() {
        const fs::path dir = testRoot() / "calib-cancel";
        fs::remove_all(dir);
        fs::copy(study_, dir, fs::copy_options::recursive);
        auto w = makeWindow();
        QVERIFY(w->openStudy(dir));
        CalibrationPage* page = w->calibrationPage();
        QVERIFY2(page->results() != nullptr, qPrintable(page->statusLabel()->text()));
        const std::string before = readFile(dir / "calibration" / "calibration.json");
        const QString measuredBefore = cell(*page->table("validation"), 0, "predicted");
        const int screeningRows = page->table("screening")->rowCount();

        page->setRunSetup(standInFactory(true), standInOptions(2));
        const int id = page->startCalibration();
        QVERIFY(id > 0);
        QVERIFY(!page->runButton()->isEnabled());
        QCOMPARE(page->startCalibration(), 0);  // one run at a time
        QTest::qWait(300);
        QVERIFY(w->jobs().job(id)->state == JobManager::State::Running);
        w->jobs().cancel(id);
        QVERIFY(w->jobs().waitForAll(30000));
        QVERIFY(w->jobs().job(id)->state == JobManager::State::Cancelled);
        QVERIFY(page->runButton()->isEnabled());
        QVERIFY(page->statusLabel()->text().contains("cancelled"));
        QCOMPARE(readFile(dir / "calibration" / "calibration.json"), before);
        QCOMPARE(cell(*page->table("validation"), 0, "predicted"), measuredBefore);
        QCOMPARE(page->table("screening")->rowCount(), screeningRows);
        QVERIFY(page->paretoItems().me != nullptr);

        // Still usable: a full run (fast stand-in, another seed) replaces the results.
        page->setRunSetup(standInFactory(false), standInOptions(5));
        const int id2 = page->startCalibration();
        QVERIFY(id2 > 0);
        QVERIFY(w->jobs().waitForAll(120000));
        QVERIFY2(w->jobs().job(id2)->state == JobManager::State::Done, qPrintable(w->jobs().job(id2)->error));
        const std::string after = readFile(dir / "calibration" / "calibration.json");
        QVERIFY(after != before);
        const Csv vcsv = readCsv(dir / "calibration" / "validation.csv");
        QCOMPARE(cell(*page->table("validation"), 0, "predicted").toStdString(),
                 g(std::stod(vcsv.rows[0][static_cast<std::size_t>(vcsv.col("simulated"))]), 4));
        QVERIFY(page->overlayPlots().size() >= 2);
    }

    // The Setup tab is `petiolab calibrate`'s options: at first the CLI's
    // defaults; then a target left out, another weighted twice, torsion held
    // out and explicit ranges give what the same CLI strings give, and a run
    // writes those targets, that weight and that held-out kind.
    void setupTabGivesWhatTheCliIsGiven() {
        const fs::path dir = testRoot() / "calib-setup";
        fs::remove_all(dir);
        fs::copy(study_, dir, fs::copy_options::recursive);
        auto w = makeWindow();
        QVERIFY(w->openStudy(dir));
        QElapsedTimer t;
        t.start();
        while ((w->document().analysisPending() || !w->document().analysis()) && t.elapsed() < 60000)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        CalibrationPage* page = w->calibrationPage();
        CalibrationSetupPanel* panel = page->setupPanel();
        const std::vector<std::string> offered = defaultTargetSpecs(*w->document().analysis());
        QCOMPARE(panel->targetsEditor()->rowCount(), static_cast<int>(offered.size()));
        const CalibrationSetup cliDefaults;
        const CalibrationSetup shown = page->setup();
        QCOMPARE(shown.targets, cliDefaults.targets);
        QCOMPARE(shown.holdout, cliDefaults.holdout);
        QCOMPARE(shown.ranges, cliDefaults.ranges);
        QCOMPARE(shown.base, cliDefaults.base);
        QCOMPARE(shown.preset, cliDefaults.preset);

        // Leave out the first target, weight the fifth twice, hold torsion out.
        QVERIFY(offered.size() >= 6 && offered[0].rfind("tension.", 0) == 0);
        panel->targetsEditor()->item(0, 0)->setCheckState(Qt::Unchecked);
        qobject_cast<QDoubleSpinBox*>(panel->targetsEditor()->cellWidget(4, 2))->setValue(2.0);
        panel->holdoutCombo()->setCurrentText("torsion");
        std::string cliTargets;
        for (std::size_t i = 1; i < offered.size(); ++i)
            cliTargets += (i > 1 ? "," : "") + offered[i] + (i == 4 ? ":2" : "");
        QCOMPARE(page->setup().targets, cliTargets);
        QCOMPARE(page->setup().holdout, std::string("torsion"));
        // A new analysis of the study (an edited window) keeps these choices.
        panel->offerStudy(*w->document().analysis());
        QCOMPARE(page->setup().targets, cliTargets);
        QCOMPARE(page->setup().holdout, std::string("torsion"));

        // Explicit ranges: the listed factors but the last, as name:low:high.
        panel->rangesCombo()->setCurrentIndex(2);
        QTableWidget& factors = *panel->factorsEditor();
        QVERIFY(factors.isEnabled() && factors.rowCount() == 5);
        factors.item(4, 0)->setCheckState(Qt::Unchecked);
        factors.item(0, 3)->setText("4e9");
        const ParameterSet base = standInOptions().base;
        const CalibrationWorkflowOptions fromPage = calibrationOptions(page->setup(), base);
        CalibrationSetup cli;
        cli.targets = cliTargets;
        cli.holdout = "torsion";
        cli.ranges = "bond_normal_stiffness_N_per_m3:1e9:4e9,bond_shear_stiffness_N_per_m3:2.5e9:7.5e9,"
                     "bond_normal_strength_Pa:1e11:2e11,bond_shear_strength_Pa:5e10:1e11";
        const CalibrationWorkflowOptions fromCli = calibrationOptions(cli, base);
        QVERIFY(fromPage.targets == fromCli.targets);
        QVERIFY(fromPage.holdout == fromCli.holdout);
        QCOMPARE(fromPage.factors.size(), fromCli.factors.size());
        for (std::size_t i = 0; i < fromCli.factors.size(); ++i) {
            QCOMPARE(fromPage.factors[i].name, fromCli.factors[i].name);
            QCOMPARE(fromPage.factors[i].low, fromCli.factors[i].low);
            QCOMPARE(fromPage.factors[i].high, fromCli.factors[i].high);
        }
        // An unreadable bound is refused before any run, naming the cell.
        factors.item(1, 2)->setText("lots");
        QCOMPARE(page->startCalibration(), 0);
        QVERIFY2(page->statusLabel()->text().contains("bond_shear_stiffness_N_per_m3 low"),
                 qPrintable(page->statusLabel()->text()));

        // A run (stand-in) with the data ranges and the chosen targets.
        panel->rangesCombo()->setCurrentIndex(0);
        page->setRunSetup(standInFactory(false), standInOptions(3));
        const int id = page->startCalibration();
        QVERIFY2(id > 0, qPrintable(page->statusLabel()->text()));
        QVERIFY(w->jobs().waitForAll(120000));
        QVERIFY2(w->jobs().job(id)->state == JobManager::State::Done, qPrintable(w->jobs().job(id)->error));
        const nlohmann::json j = nlohmann::json::parse(readFile(dir / "calibration" / "calibration.json"));
        const nlohmann::json before = nlohmann::json::parse(readFile(study_ / "calibration" / "calibration.json"));
        std::vector<std::string> fitted, expected;
        std::map<std::string, double> weight, weightBefore;
        for (const auto& x : j.at("targets")) {
            fitted.push_back(x.at("id").get<std::string>());
            weight[fitted.back()] = x.at("weight").get<double>();
        }
        for (const auto& x : before.at("targets")) weightBefore[x.at("id").get<std::string>()] = x.at("weight").get<double>();
        for (std::size_t i = 1; i < offered.size(); ++i)
            if (offered[i].rfind("torsion.", 0) != 0) expected.push_back(offered[i]);
        QVERIFY(fitted == expected);
        bool heldTorsion = false;
        for (const auto& x : j.at("held_out_targets"))
            heldTorsion = heldTorsion || x.at("id").get<std::string>().rfind("torsion.", 0) == 0;
        QVERIFY(heldTorsion);
        // Weights are normalised, so compare ratios: the doubled target against
        // an unchanged one, here and in the default calibration.
        const std::string& doubled = offered[4];
        const std::string& other = offered[3];
        const double ratio = (weight.at(doubled) / weight.at(other)) / (weightBefore.at(doubled) / weightBefore.at(other));
        QVERIFY2(std::abs(ratio - 2.0) < 1e-9, qPrintable(QString::number(ratio, 'g', 17)));
    }

    // The Curves page offers each quantity per test kind, as bars or boxes; a
    // box per group of the analysis, holding that group's n values.
    void curvesPageGroupBoxes() {
        MainWindow* w = window_.get();
        QElapsedTimer t;
        t.start();
        while ((w->document().analysisPending() || !w->document().analysis()) && t.elapsed() < 60000)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        const auto analysis = w->document().analysis();
        QVERIFY(analysis != nullptr);
        CurvesPage* page = w->curvesPage();
        QVERIFY(page->groupQuantityCombo()->findText("peak_force_N (tension)") >= 0);
        QVERIFY(page->groupQuantityCombo()->findText("peak_force_N (bending)") >= 0);
        page->groupQuantityCombo()->setCurrentText("G_MPa (torsion)");
        page->groupChartStyleCombo()->setCurrentIndex(1);
        int boxes = 0, expected = 0;
        for (int i = 0; i < page->groupPlot()->plottableCount(); ++i)
            if (auto* b = qobject_cast<QCPStatisticalBox*>(page->groupPlot()->plottable(i))) boxes += b->dataCount();
        for (const auto& g : analysis->groups) expected += g.quantity == "G_MPa" ? 1 : 0;
        QVERIFY(expected > 0);
        QCOMPARE(boxes, expected);
        w->pages()->setCurrentWidget(page);
        QTest::qWait(30);
        QVERIFY(w->grab().save(QString::fromStdString((testRoot() / "curves-box-chart.png").string())));
        page->groupChartStyleCombo()->setCurrentIndex(0);
    }

    // Every tab of the page to PNG, and the report with the calibration to PDF.
    void pageAndReportRender() {
        MainWindow* w = window_.get();
        w->pages()->setCurrentWidget(w->calibrationPage());
        CalibrationPage* page = w->calibrationPage();
        const std::vector<std::string> names = {"setup",      "designs",         "anova",    "pareto", "surface",
                                                "validation", "identifiability", "overlays", "summary"};
        QCOMPARE(page->tabs()->count(), static_cast<int>(names.size()));
        for (int i = 0; i < page->tabs()->count(); ++i) {
            page->tabs()->setCurrentIndex(i);
            QTest::qWait(30);
            const std::string name = "calibration-" + names[static_cast<std::size_t>(i)] + ".png";
            const QString file = QString::fromStdString((testRoot() / name).string());
            QVERIFY(w->grab().save(file));
            QVERIFY(QImage(file).width() >= 1000);
        }
        const Study study = loadStudy(study_, true);
        NullFeedback quiet;
        const StudyAnalysisResult analysis = analyseStudy(study, analysisOptionsOf(study), quiet);
        const ReportDocument doc = buildReport(study, analysis);
        int pareto = 0, surface = 0, overlays = 0, calibrationHeading = 0;
        for (const auto& b : doc.blocks) {
            if (b.kind == ReportBlock::Kind::Heading && b.text == "Calibration") ++calibrationHeading;
            if (b.kind != ReportBlock::Kind::Figure) continue;
            if (b.text.find("Pareto") != std::string::npos) ++pareto;
            if (b.text.find("Response surface") != std::string::npos) ++surface;
            if (b.text.find("measured and simulated") != std::string::npos) ++overlays;
        }
        // One Pareto chart and one response surface per target of each stage.
        const CalibrationResults cr = loadCalibrationResults(study_ / "calibration");
        int perTarget = 0;
        for (const auto& stage : cr.stageNames()) perTarget += static_cast<int>(cr.targetIds(stage).size());
        QCOMPARE(perTarget, 9);  // stiffness: 3 slopes; strength: every target
        QCOMPARE(calibrationHeading, 1);
        QCOMPARE(pareto, perTarget);
        QCOMPARE(surface, perTarget);
        QVERIFY(overlays >= 2);
        const fs::path pdf = testRoot() / "calibration-report.pdf";
        fs::remove(pdf);
        writeStudyReport(study, analysis, pdf, quiet);
        const std::string bytes = readFile(pdf);
        QVERIFY(bytes.rfind("%PDF", 0) == 0);
        QVERIFY(bytes.size() > 100000);
    }
};

QTEST_MAIN(CalibrationPageTest)
#include "calibration_test.moc"
