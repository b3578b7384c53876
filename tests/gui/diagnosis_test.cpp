// The Diagnosis page on a continuum-truth study whose left torsion specimens
// carry 30 % more torque (tests/app/DiagnosisStandIn.h), diagnosed through
// the page with the beam-and-shaft stand-in instead of the DEM: the verdict
// is helical_fibres, the heat map has one row per group and contrast and one
// column per compared phase, its crosses are the cells diagnosis.json calls
// discrepant, the shrink tab has a pair of bars and a row per held-out cell,
// the curves tab overlays each held-out group's lab curve with the
// calibrated and the refitted model's (the left torsion refitted with the
// fibres carries more torque than the calibrated model), a window opened
// afterwards shows the same from the file, and so does the exported report.
// Without a calibrated model the page refuses to start and says why.
#include <QtTest>

#include <QLabel>
#include <QPushButton>
#include <QStandardPaths>
#include <QTableWidget>

#include <qcustomplot.h>

#include "GuiTestStudy.h"
#include "app/gui/DiagnosisPage.h"
#include "app/gui/JobManager.h"
#include "app/gui/MainWindow.h"
#include "app/report/ReportExport.h"
#include "core/AtomicFile.h"
#include "tests/app/DiagnosisStandIn.h"

using namespace petiolab;
using namespace petiolab::app;
using namespace petiolab::guitest;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<MainWindow> makeWindow() {
    auto w = std::make_unique<MainWindow>();
    w->setInteractive(false);
    w->unsavedPolicy = [] { return MainWindow::SaveChoice::Discard; };
    w->recoveryPolicy = [] { return false; };
    w->resize(1400, 900);
    w->show();
    return w;
}

DiagnosisOptions standInOptions() {
    DiagnosisOptions o;
    o.gapMap.parameters = diagnosistest::nominal();
    o.gapMap.phases = {"slope", "peak"};
    o.gapMap.replicates = 1;
    o.gapMap.jobs = 2;
    return o;
}

}  // namespace

class DiagnosisPageTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("PetioLabTest");
        QCoreApplication::setApplicationName("petiolab-gui-diagnosis-test");
    }

    void runThroughThePageAndReopen() {
        const fs::path dir = testRoot() / "diagnosis-handed";
        fs::remove_all(dir);
        diagnosistest::truthStudy(diagnosistest::Truth::Handed, 2, dir);
        auto w = makeWindow();
        QVERIFY2(w->openStudy(dir), qPrintable(w->lastError()));
        DiagnosisPage* page = w->diagnosisPage();
        QVERIFY(page->diagnosis() == nullptr);
        QCOMPARE(page->startDiagnosis(), 0);  // no calibration/optimum.json
        QVERIFY(page->statusLabel()->text().contains("no calibrated model"));

        page->setRunSetup([] { return std::make_unique<diagnosistest::BeamAndShaftModelWithEffects>(); }, standInOptions());
        const int id = page->startDiagnosis();
        QVERIFY(id > 0);
        QVERIFY(!page->runButton()->isEnabled());
        QVERIFY(w->jobs().waitForAll(120000));
        QVERIFY2(w->jobs().job(id)->state == JobManager::State::Done, qPrintable(w->jobs().job(id)->error));
        QVERIFY(page->runButton()->isEnabled());
        QCOMPARE(page->verdictLabel()->text(), QString("Verdict: helical_fibres"));

        const auto file = nlohmann::json::parse(readFile(dir / "diagnosis" / "diagnosis.json"));
        int withT = 0, discrepant = 0;
        for (const auto& c : file["gap_map"]["cells"]) {
            withT += c["t"].is_number();
            discrepant += c["discrepant"].get<bool>();
        }
        const GapHeatMapItems& items = page->heatMapItems();
        // 12 groups, 3 left/right contrasts, 4 trends across the moisture groups
        // (tension, bending, left and right torsion; the truth records 60, 70, 80 %)
        QCOMPARE(items.rows.size(), std::size_t{12 + 3 + 4});
        QCOMPARE(items.columns, (std::vector<std::string>{"slope", "peak"}));
        QCOMPARE(items.cells, withT);
        QCOMPARE(items.crosses, discrepant);
        QVERIFY(discrepant > 0);
        QCOMPARE(page->rankingTable()->rowCount(), 3);  // the stand-in's three effects
        QVERIFY(page->limitsTable()->rowCount() >= 1);   // uniform_softening: not testable
        // The held-out shrink: one pair of bars and one table row per held-out
        // cell of diagnosis.json, its sentence naming the effect.
        const std::size_t heldOut = file["shrink"].size();
        QVERIFY(heldOut > 0);
        QCOMPARE(page->shrinkItems().rows.size(), heldOut);
        QVERIFY(page->shrinkItems().before && page->shrinkItems().after);
        QCOMPARE(static_cast<std::size_t>(page->shrinkItems().after->data()->size()), heldOut);
        QCOMPARE(static_cast<std::size_t>(page->shrinkTable()->rowCount()), heldOut);
        QVERIFY(page->shrinkLabel()->text().contains("With helical_fibres (the verdict)"));
        QVERIFY(page->shrinkLabel()->text().contains("bootstrap"));
        // The held-out curves: one entry per fold and kind, three curves each.
        const std::size_t curves = file["held_out_curves"].size();
        QVERIFY(curves >= 3);
        QCOMPARE(static_cast<std::size_t>(page->curvePicker()->count()), curves);
        bool sawLeft = false, sawRight = false;
        for (int i = 0; i < page->curvePicker()->count(); ++i) {
            page->curvePicker()->setCurrentIndex(i);
            const HeldOutCurveItems& c = page->curveItems();
            QVERIFY(c.measured && c.baseline && c.withEffect);
            QVERIFY(c.withEffect->data()->size() > 10);
            const QString label = page->curvePicker()->currentText();
            if (!label.startsWith("torsion")) continue;
            auto peak = [](QCPGraph* g) {
                double m = 0;
                for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) m = std::max(m, it->value);
                return m;
            };
            // The fibres' extra torque on the left, none on the right.
            if (label.contains("left")) {
                sawLeft = true;
                QVERIFY(peak(c.withEffect) > 1.1 * peak(c.baseline));
            } else {
                sawRight = true;
                QVERIFY(std::abs(peak(c.withEffect) / peak(c.baseline) - 1.0) < 0.1);
            }
        }
        QVERIFY(sawLeft && sawRight);

        auto again = makeWindow();
        QVERIFY(again->openStudy(dir));
        DiagnosisPage* reopened = again->diagnosisPage();
        QVERIFY2(reopened->diagnosis() != nullptr, qPrintable(reopened->statusLabel()->text()));
        QCOMPARE(reopened->verdictLabel()->text(), page->verdictLabel()->text());
        QCOMPARE(reopened->heatMapItems().crosses, discrepant);
        QCOMPARE(reopened->shrinkItems().rows.size(), heldOut);

        // The report carries the same: its section, the shrink's sentence,
        // figure and table.
        const fs::path report = testRoot() / "diagnosis-handed-report.html";
        NullFeedback fb;
        exportStudyReport(dir, report, fb);
        const std::string html = readFile(report);
        QVERIFY(html.find("Sim-to-real gap diagnosis") != std::string::npos);
        QVERIFY(html.find("Held-out shrink with helical_fibres") != std::string::npos);
        QVERIFY(html.find("a shrink of") != std::string::npos);
        QVERIFY(html.find("Held-out shrink: each held-out cell") != std::string::npos);
        QVERIFY(html.find("measured vs calibrated vs refitted with helical_fibres") != std::string::npos);
    }
};

QTEST_MAIN(DiagnosisPageTest)
#include "diagnosis_test.moc"
