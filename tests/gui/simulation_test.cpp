// Widget tests of the Simulation page (issue 7), offscreen.
//
// What is checked, and against what:
//  - a run started with the Run button gives exactly the curve and peak of a
//    direct sim::runDemTest call with the same inputs written out here by hand
//    (the function `petiolab simulate` calls; same seed and threads => the solver
//    is deterministic, so equality is exact), its exported curve CSV is byte for
//    byte what writeCurveCsv (the CLI's --out writer) makes of that curve, and the
//    specimen view shows the bending fixtures where the protocol puts them
//    (supports at (L ∓ span)/2, indenter at L/2, lowered by the end deflection);
//  - a cancelled run ends Cancelled, leaves no result and nothing to export, and
//    a new run afterwards completes;
//  - the event loop keeps turning while a simulation runs (longest gap between
//    20 ms timer ticks under 500 ms: responsiveness, not speed);
//  - the Images page's section outline of a half annulus encloses the analytic
//    area π (R² − r²) / 2 (within 2 %) and becomes the run's polygon section;
//  - the overlay's R_f is DESIGN.md's |F_meas − F_sim| / F_meas × 100 % of the
//    two peaks, and the page with a finished run is rendered to a PNG.
#include <algorithm>
#include <QtTest>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QUndoStack>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTimer>
#include <opencv2/imgproc.hpp>
#include <qcustomplot.h>

#include "GuiTestStudy.h"
#include "app/gui/ImagesPage.h"
#include "app/gui/JobDock.h"
#include "app/gui/JobManager.h"
#include "app/gui/MainWindow.h"
#include "app/gui/SimulationPage.h"
#include "app/gui/SpecimenView.h"
#include "app/gui/StudyDocument.h"
#include "core/AtomicFile.h"
#include "core/CurveCsv.h"
#include "core/Error.h"
#include "sim/DemRun.h"
#include "sim/ModelParameters.h"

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
    w->resize(1280, 860);
    w->show();
    w->pages()->setCurrentWidget(w->simulationPage());
    return w;
}

// The small bending run of these tests: 20 mm specimen, radius 2 mm, span
// 14 mm, 1 mm deflection at the study's 5 mm/s, coarse resolution, seed 1.
// `petiolab simulate ARGS --json`, its summary in `json`; false (with the
// error in the test log) when it failed. Generous time: a sanitized build
// runs the solver many times slower.
bool runSimulateCli(QStringList args, nlohmann::json& json) {
    QProcess cli;
    cli.setProcessChannelMode(QProcess::SeparateChannels);
    cli.start(QString(PETIOLAB_BINARY_DIR) + "/bin/petiolab", QStringList{"simulate"} + args + QStringList{"--json"});
    if (!cli.waitForFinished(900000) || cli.exitCode() != 0) {
        qWarning("petiolab simulate failed: %s", cli.readAllStandardError().constData());
        return false;
    }
    json = nlohmann::json::parse(cli.readAllStandardOutput().toStdString());
    return true;
}

void smallBending(SimulationPage& p, int presetIndex = 0) {
    p.testCombo()->setCurrentIndex(p.testCombo()->findData("bending"));
    p.presetCombo()->setCurrentIndex(presetIndex);
    p.lengthSpin()->setValue(20.0);
    p.radiusSpin()->setValue(2.0);
    p.spanSpin()->setValue(14.0);
    p.endSpin()->setValue(1.0);
    p.speedSpin()->setValue(5.0);
    p.qualityCombo()->setCurrentText("coarse");
    p.seedSpin()->setValue(1);
    p.threadsSpin()->setValue(1);
}

// The same run spelled out for sim::runDemTest, as `petiolab simulate --test
// bending --preset study-calibrated --radius-mm 2 --length-mm 20 --span-mm 14
// --end 1 --quality coarse --seed 1` builds it.
sim::DemRunReport directSmallBending(double rampFraction = -1.0) {
    SpecimenGeometry g;
    g.length_m = 20.0 * 1e-3;
    g.radius_m = 2.0 * 1e-3;
    g.radiusKind = "as given";
    SimulationProtocol p;
    p.kind = TestKind::Bending;
    p.span_m = 14.0 * 1e-3;
    p.rateSi = 5.0 * 1e-3;
    p.endDisplacement = 1.0 * 1e-3;
    sim::DemRunSettings s;
    s.preset = "coarse";
    s.seed = 1;
    s.threads = 1;
    s.rampFraction = rampFraction;
    NullFeedback fb;
    return sim::runDemTest(sim::loadPreset("study-calibrated"), g, p, s, fb);
}

// A ceiling, not a measure: a run ends long before it in the normal build;
// the sanitized build's solver is about ten times slower (CTest's timeout
// bounds the whole test).
bool waitForRun(SimulationPage& page, int timeoutMs = 600000) {
    QElapsedTimer t;
    t.start();
    while (page.isRunning() && t.elapsed() < timeoutMs) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return !page.isRunning();
}

}  // namespace

class SimulationPageTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("PetioLabTest");
        QCoreApplication::setApplicationName("petiolab-gui-test");
    }

    // Every parameter edit is one undo step; a preset choice (which fills
    // the five bond fields) is one step too, and undo restores every field.
    void parameterEditsAreUndoable() {
        auto w = makeWindow();
        SimulationPage& page = *w->simulationPage();
        QUndoStack& undo = w->document().undoStack();
        undo.clear();
        const double radius0 = page.radiusSpin()->value();
        page.radiusSpin()->setValue(radius0 + 0.5);
        emit page.radiusSpin()->editingFinished();
        QCoreApplication::processEvents();
        QCOMPARE(undo.count(), 1);
        emit page.radiusSpin()->editingFinished();  // nothing changed: no new step
        QCoreApplication::processEvents();
        QCOMPARE(undo.count(), 1);

        const int preset0 = page.presetCombo()->currentIndex();
        const double sn0 = page.normalStiffnessSpin()->value();
        int other = -1;
        for (int i = 0; i < page.presetCombo()->count() && other < 0; ++i) {
            page.presetCombo()->setCurrentIndex(i);
            if (page.normalStiffnessSpin()->value() != sn0) other = i;
        }
        QVERIFY2(other >= 0, "no shipped preset with another normal stiffness");
        page.presetCombo()->setCurrentIndex(preset0);
        QCOMPARE(page.normalStiffnessSpin()->value(), sn0);
        page.presetCombo()->setCurrentIndex(other);
        emit page.presetCombo()->activated(other);
        QCoreApplication::processEvents();
        QCOMPARE(undo.count(), 2);
        const double snOther = page.normalStiffnessSpin()->value();

        undo.undo();
        QCOMPARE(page.presetCombo()->currentIndex(), preset0);
        QCOMPARE(page.normalStiffnessSpin()->value(), sn0);
        QCOMPARE(page.radiusSpin()->value(), radius0 + 0.5);
        undo.undo();
        QCOMPARE(page.radiusSpin()->value(), radius0);
        undo.redo();
        undo.redo();
        QCOMPARE(page.radiusSpin()->value(), radius0 + 0.5);
        QCOMPARE(page.presetCombo()->currentIndex(), other);
        QCOMPARE(page.normalStiffnessSpin()->value(), snOther);
    }

    // A finished run is recorded in the study (results.simulations) as one
    // undoable edit, with the run's own features, and listed in the browser.
    void finishedRunIsRecordedInTheStudy() {
        const fs::path dir = writeHandStudy("sim-record");  // a copy of its own: the test edits it
        auto w = makeWindow();
        QVERIFY(w->openStudy(dir));
        w->pages()->setCurrentWidget(w->simulationPage());
        SimulationPage& page = *w->simulationPage();
        StudyDocument& doc = w->document();
        QVERIFY(doc.isOpen());
        QVERIFY(!doc.study().results.contains("simulations"));
        smallBending(page);
        doc.undoStack().clear();
        page.runButton()->click();
        QVERIFY(waitForRun(page));
        QVERIFY(page.result() != nullptr);
        const auto& sims = doc.study().results.at("simulations");
        QCOMPARE(static_cast<int>(sims.size()), 1);
        const auto& rec = sims.at("simulation-1");
        QCOMPARE(rec.at("test").get<std::string>(), std::string("bending"));
        QCOMPARE(rec.at("features").at("peak_force_N").get<double>(),
                 page.result()->report.test.features.at("peak_force_N"));
        QVERIFY(page.result()->lab.ok);
        QCOMPARE(rec.at("lab_analysis_features").at("slope_N_per_mm").get<double>(),
                 page.result()->lab.features.at("slope_N_per_mm"));
        QCOMPARE(rec.at("particles").get<int>(), page.result()->report.info.particles);
        QCOMPARE(doc.undoStack().count(), 1);
        QVERIFY(doc.isModified());
        doc.undoStack().undo();
        QVERIFY(!doc.study().results.contains("simulations"));
        doc.undoStack().redo();
        QCOMPARE(static_cast<int>(doc.study().results.at("simulations").size()), 1);
    }

    void runViaPageGivesTheCliNumbers() {
        auto w = makeWindow();
        SimulationPage& page = *w->simulationPage();
        smallBending(page);
        QVERIFY(!page.exportCsvButton()->isEnabled());
        QSignalSpy finished(&page, &SimulationPage::runFinished);
        page.runButton()->click();
        QVERIFY(page.isRunning());
        QVERIFY(!page.runButton()->isEnabled());
        QVERIFY(waitForRun(page));
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.first().first().toBool(), true);
        QCOMPARE(w->jobs().jobs().back()->state, JobManager::State::Done);
        const SimulationPage::FinishedRun* r = page.result();
        QVERIFY(r != nullptr);
        QVERIFY(page.exportCsvButton()->isEnabled());
        QVERIFY(page.liveFramesShown() >= 1);

        const sim::DemRunReport direct = directSmallBending();
        const Curve& a = r->report.test.curve;
        const Curve& b = direct.test.curve;
        QCOMPARE(a.x.size(), b.x.size());
        QVERIFY(a.x == b.x);
        QVERIFY(a.y == b.y);
        QCOMPARE(r->report.test.features.at("peak_force_N"), direct.test.features.at("peak_force_N"));
        QVERIFY(direct.test.features.at("peak_force_N") > 0);
        // The plot shows that curve in lab units (mm, N).
        QCOMPARE(page.shownCurveX().size(), b.x.size());
        QCOMPARE(page.shownCurveX().back(), b.x.back() * 1e3);
        QCOMPARE(page.shownCurveY().back(), b.y.back());

        // Export: the curve CSV is the CLI's file (writeCurveCsv of the same curve).
        const fs::path out = testRoot() / "sim-export";
        fs::remove_all(out);
        fs::create_directories(out);
        page.exportCurveCsv(out / "page_curve.csv");
        writeCurveCsv(out / "direct_curve.csv", b);
        QCOMPARE(readFile(out / "page_curve.csv"), readFile(out / "direct_curve.csv"));
        page.exportSummaryJson(out / "summary.json");
        const nlohmann::json summary = nlohmann::json::parse(readFile(out / "summary.json"));
        QCOMPARE(summary["features"]["peak_force_N"].get<double>(), direct.test.features.at("peak_force_N"));
        QCOMPARE(summary["preset"].get<std::string>(), std::string("coarse"));
        // The lab's analysis of the curve (what calibration compares), as the
        // CLI's summary has it, is in the page's summary, its record and its
        // status, before the solver's quick reads. Its slope is the curve's:
        // positive, at least 0.9 x the secant to the peak (a curve softens
        // before its peak) and at most 3 x it.
        QVERIFY(r->lab.ok);
        const double labSlope = r->lab.features.at("slope_N_per_mm");
        QCOMPARE(summary["lab_analysis_features"]["slope_N_per_mm"].get<double>(), labSlope);
        const auto peak = std::max_element(b.y.begin(), b.y.end());
        const double secant_N_per_mm = *peak / (b.x[static_cast<std::size_t>(peak - b.y.begin())] * 1e3);
        QVERIFY2(labSlope > 0.9 * secant_N_per_mm && labSlope < 3.0 * secant_N_per_mm,
                 qPrintable(QString("lab slope %1, secant %2").arg(labSlope).arg(secant_N_per_mm)));
        const QString status = page.statusLabel()->text();
        const int labAt = status.indexOf("the lab's curve analysis");
        QVERIFY(labAt >= 0);
        QVERIFY(status.indexOf("slope_N_per_mm = " + QString::number(labSlope, 'g', 5), labAt) > labAt);
        QVERIFY(status.indexOf("the solver's quick reads") > labAt);
        // VTK: one frame at the start and one per 1/20 of the deflection (21),
        // spheres and bonds each, their two .pvd collections, the bond breaks CSV.
        const auto files = page.exportVtk(out / "vtk");
        QCOMPARE(static_cast<int>(files.size()), 2 * 21 + 2 + 1);
        QVERIFY(fs::exists(out / "vtk" / "specimen_spheres.pvd"));
        QVERIFY(readFile(out / "vtk" / "specimen_spheres.pvd").find("specimen_spheres_00020.vtp") != std::string::npos);

        // The side view: every sphere, and the fixtures where the protocol puts them.
        const SpecimenView& view = *page.specimenView();
        QCOMPARE(view.shownParticles(), direct.info.particles);
        QVERIFY(r->finalFrame.final);
        QCOMPARE(r->finalFrame.fixtures.size(), std::size_t(3));
        QCOMPARE(r->finalFrame.fixtures[0].x_mm, (20.0 - 14.0) / 2);
        QCOMPARE(r->finalFrame.fixtures[1].x_mm, (20.0 + 14.0) / 2);
        QCOMPARE(r->finalFrame.fixtures[2].x_mm, 10.0);
        // The spheres under the indenter follow it: the largest |x − x0| is about
        // the 1 mm deflection (not far beyond: the specimen is not thrown about).
        QVERIFY2(view.displacementMax_mm() > 0.5 && view.displacementMax_mm() < 1.5,
                 qPrintable(QString::number(view.displacementMax_mm())));
    }

    void torsionInDegreesAndNewtonMillimetres() {
        // Right-handed torsion at the study's 360 °/min to 10°: the page's lab
        // units (° and N·mm) are the solver's SI curve × 180/π and × 1000, and
        // the run is the one runDemTest gives for 360 °/min = 2π/60 rad/s.
        auto w = makeWindow();
        SimulationPage& page = *w->simulationPage();
        smallBending(page);
        page.testCombo()->setCurrentIndex(page.testCombo()->findData("torsion"));
        QCOMPARE(page.speedSpin()->value(), 360.0);
        QVERIFY(page.speedSpin()->suffix().contains("°/min"));
        page.endSpin()->setValue(10.0);
        const auto combos = page.findChildren<QComboBox*>();
        for (QComboBox* c : combos)
            if (c->findText("right-handed") >= 0) c->setCurrentIndex(c->findText("right-handed"));
        QVERIFY(page.run() != 0);
        QVERIFY(waitForRun(page));
        QVERIFY2(page.result() != nullptr, qPrintable(page.statusLabel()->text()));
        SpecimenGeometry g;
        g.length_m = 20e-3;
        g.radius_m = 2e-3;
        SimulationProtocol p;
        p.kind = TestKind::Torsion;
        p.direction = TwistDirection::Right;
        p.rateSi = 2 * M_PI / 60;
        p.endDisplacement = 10 * M_PI / 180;
        sim::DemRunSettings st;
        st.preset = "coarse";
        NullFeedback fb;
        const sim::DemRunReport direct = sim::runDemTest(sim::loadPreset("study-calibrated"), g, p, st, fb);
        const Curve& c = page.result()->report.test.curve;
        QCOMPARE(c.y.size(), direct.test.curve.y.size());
        for (std::size_t i = 0; i < c.y.size(); ++i) QVERIFY(std::abs(c.y[i] - direct.test.curve.y[i]) <= 1e-12 * std::abs(direct.test.curve.y[i]) + 1e-18);
        // The last sample is at the step that reaches 10° (one step past at most).
        QCOMPARE(page.shownCurveX().back(), c.x.back() * 180 / M_PI);
        QVERIFY2(page.shownCurveX().back() >= 10.0 - 1e-9 && page.shownCurveX().back() < 10.1,
                 qPrintable(QString::number(page.shownCurveX().back(), 'g', 12)));
        QCOMPARE(page.shownCurveY().back(), c.y.back() * 1e3);
        QCOMPARE(page.curvePlot()->xAxis->label(), QString("Angle (°)"));
        QCOMPARE(page.curvePlot()->yAxis->label(), QString("Torque (N·mm)"));
    }

    // Issue 15: `petiolab simulate` and the page fill one LabSimulationRequest
    // and run it with runLabSimulation. The same right-handed torsion (lab
    // units: °/min and °) from the CLI binary and from the page gives the same
    // solver features and lab analysis, and the same files: the curve and bond
    // break CSVs byte for byte, the summary JSON key for key except the
    // wall-clock timings and the folder in its file paths.
    void cliAndPageRunOneRequestAlike() {
        const fs::path cliOut = testRoot() / "sim-cli-vs-page" / "cli";
        fs::remove_all(cliOut.parent_path());
        nlohmann::json cliJson;
        QVERIFY(runSimulateCli({"--test", "torsion", "--direction", "right", "--preset", "study-calibrated",
                                "--radius-mm", "2", "--length-mm", "20", "--speed", "360", "--end", "10", "--quality",
                                "coarse", "--seed", "1", "--threads", "1", "--out",
                                QString::fromStdString(cliOut.string())},
                               cliJson));

        auto w = makeWindow();
        SimulationPage& page = *w->simulationPage();
        smallBending(page);
        page.testCombo()->setCurrentIndex(page.testCombo()->findData("torsion"));
        page.endSpin()->setValue(10.0);  // the speed box holds the study's 360 °/min
        const auto combos = page.findChildren<QComboBox*>();
        for (QComboBox* c : combos)
            if (c->findText("right-handed") >= 0) c->setCurrentIndex(c->findText("right-handed"));
        QVERIFY(page.run() != 0);
        QVERIFY(waitForRun(page, 900000));
        const SimulationPage::FinishedRun* r = page.result();
        QVERIFY2(r != nullptr, qPrintable(page.statusLabel()->text()));

        QVERIFY(r->lab.ok);
        QVERIFY(cliJson.at("features") == nlohmann::json(r->report.test.features));
        QVERIFY(cliJson.at("lab_analysis_features") == nlohmann::json(r->lab.features));
        for (const std::string name : {"torsion_curve.csv", "torsion_bond_breaks.csv"})
            QVERIFY2(readFile(cliOut / name) == readFile(r->outDir / name), name.c_str());
        // The summaries both runs left in their folders.
        auto comparable = [](nlohmann::json j) {
            for (const char* timing : {"wall_time_s", "steps_per_s", "particle_steps_per_s", "bond_steps_per_s"})
                j["diagnostics"].erase(timing);
            for (auto& f : j["files"]) f = fs::path(f.get<std::string>()).filename().string();
            return j;
        };
        const auto cliSummary = comparable(nlohmann::json::parse(readFile(cliOut / "torsion_summary.json")));
        const auto pageSummary = comparable(nlohmann::json::parse(readFile(r->outDir / "torsion_summary.json")));
        QVERIFY(cliSummary.contains("lab_analysis_features"));
        QVERIFY2(cliSummary == pageSummary, nlohmann::json::diff(cliSummary, pageSummary).dump().c_str());
        QCOMPARE(cliSummary["specimen"]["radius_kind"].get<std::string>(), std::string("as given"));
        QCOMPARE(cliSummary["direction"].get<std::string>(), std::string("right"));
    }

    void compressionRunsOnThePageAsFromTheCli() {
        // Compression is a registered protocol like the others: the page offers
        // it, leaves the length to the test (L/D = 2, 8 mm on a 2 mm radius),
        // shows its axes and gets the CLI's numbers, Poisson's ratio included.
        nlohmann::json cliJson;
        QVERIFY(runSimulateCli({"--test", "compression", "--preset", "study-calibrated", "--radius-mm", "2", "--end",
                                "0.2", "--quality", "coarse", "--seed", "1", "--threads", "1"},
                               cliJson));

        auto w = makeWindow();
        SimulationPage& page = *w->simulationPage();
        smallBending(page);
        page.testCombo()->setCurrentIndex(page.testCombo()->findData("compression"));
        QVERIFY(!page.spanSpin()->isEnabled() && !page.gripSpin()->isEnabled());
        QCOMPARE(page.speedSpin()->suffix(), QString(" mm/min"));
        QCOMPARE(page.speedSpin()->value(), 3.0);  // the study's 3 mm/min
        page.lengthSpin()->setValue(0.0);          // the test's own length
        page.endSpin()->setValue(0.2);
        QCOMPARE(page.inputs().geometry.length_m, 8e-3);
        QCOMPARE(page.curvePlot()->xAxis->label(), QString("Displacement (mm)"));
        QVERIFY(page.run() != 0);
        QVERIFY(waitForRun(page, 900000));
        const SimulationPage::FinishedRun* r = page.result();
        QVERIFY2(r != nullptr, qPrintable(page.statusLabel()->text()));
        QVERIFY(r->report.test.features.count("poisson_ratio"));
        QVERIFY(cliJson.at("features") == nlohmann::json(r->report.test.features));
        QVERIFY(cliJson.at("lab_analysis_features") == nlohmann::json(r->lab.features));
        QCOMPARE(cliJson.at("test").get<std::string>(), std::string("compression"));
    }

    void cancelIsCleanAndANewRunWorks() {
        auto w = makeWindow();
        SimulationPage& page = *w->simulationPage();
        // A run long enough to be caught midway: 70 mm at the default resolution, 8 mm.
        page.testCombo()->setCurrentIndex(page.testCombo()->findData("bending"));
        page.lengthSpin()->setValue(70.0);
        page.radiusSpin()->setValue(2.5);
        page.spanSpin()->setValue(50.0);
        page.endSpin()->setValue(0.0);
        page.qualityCombo()->setCurrentText("default");
        const int id = page.run();
        QVERIFY(id != 0);
        QElapsedTimer t;
        t.start();
        while (page.liveFramesShown() < 2 && t.elapsed() < 30000) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QVERIFY(page.liveFramesShown() >= 2);
        QVERIFY(page.isRunning());
        // Cancel from the job dock, as a user would.
        auto* button = w->jobDock()->findChild<QPushButton*>(QString("cancel%1").arg(id));
        QVERIFY(button != nullptr);
        button->click();
        QVERIFY(waitForRun(page, 10000));
        QCOMPARE(w->jobs().job(id)->state, JobManager::State::Cancelled);
        QVERIFY(page.result() == nullptr);
        QVERIFY(!page.exportCsvButton()->isEnabled());
        QVERIFY_THROWS_EXCEPTION(petiolab::Error, page.exportCurveCsv(testRoot() / "never.csv"));
        QVERIFY(page.runButton()->isEnabled());
        QVERIFY(!page.cancelButton()->isEnabled());
        QVERIFY2(page.statusLabel()->text().contains("cancelled"), qPrintable(page.statusLabel()->text()));
        const double partialEnd = page.shownCurveX().empty() ? 0.0 : page.shownCurveX().back();
        QVERIFY(partialEnd < 8.0);  // stopped short of the 8 mm end
        // Nothing of the cancelled run arrives later.
        const std::size_t shown = page.shownCurveX().size();
        QTest::qWait(200);
        QCOMPARE(page.shownCurveX().size(), shown);

        // A new run works and is a result.
        smallBending(page);
        QSignalSpy finished(&page, &SimulationPage::runFinished);
        QVERIFY(page.run() != 0);
        QVERIFY(waitForRun(page));
        QCOMPARE(finished.count(), 1);
        QVERIFY(page.result() != nullptr);
        QCOMPARE(page.result()->report.test.curve.x.back(), directSmallBending().test.curve.x.back());
        QVERIFY(page.exportCsvButton()->isEnabled());
    }

    void eventLoopTurnsWhileSimulating() {
        auto w = makeWindow();
        SimulationPage& page = *w->simulationPage();
        smallBending(page);
        page.lengthSpin()->setValue(40.0);
        page.spanSpin()->setValue(30.0);
        page.endSpin()->setValue(3.0);
        page.qualityCombo()->setCurrentText("default");
        // The window's first layout and paint happen once, before the run.
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        QTest::qWait(300);
        int ticks = 0;
        qint64 maxGap = 0;
        QElapsedTimer sinceTick;
        QTimer timer;
        connect(&timer, &QTimer::timeout, [&] {
            ++ticks;
            maxGap = std::max(maxGap, sinceTick.restart());
        });
        sinceTick.start();
        timer.start(20);
        QElapsedTimer elapsed;
        elapsed.start();
        QVERIFY(page.run() != 0);
        QVERIFY(waitForRun(page));
        timer.stop();
        QVERIFY(page.result() != nullptr);
        const QString info = QString("%1 ticks in %2 ms, longest gap %3 ms, %4 live frames")
                                 .arg(ticks)
                                 .arg(elapsed.elapsed())
                                 .arg(maxGap)
                                 .arg(page.liveFramesShown());
        qInfo("%s", qPrintable(info));
        QVERIFY2(ticks >= 5 && maxGap < 500, qPrintable(info));
    }

    void gripsReachTheRunAndTooLongGripsAreRefused() {
        // Tension on a 30 mm specimen: 10 mm grips reach the protocol in SI; by
        // default (0) the run keeps the convention; 15 mm grips leave nothing free.
        auto w = makeWindow();
        SimulationPage& page = *w->simulationPage();
        page.testCombo()->setCurrentIndex(page.testCombo()->findData("tension"));
        page.lengthSpin()->setValue(30.0);
        QVERIFY(page.gripSpin()->isEnabled());
        QCOMPARE(page.inputs().protocol.grip_m, 0.0);
        page.gripSpin()->setValue(10.0);
        QCOMPARE(page.inputs().protocol.grip_m, 10e-3);
        page.gripSpin()->setValue(15.0);
        try {
            (void)page.inputs();
            QFAIL("grips holding the whole specimen were accepted");
        } catch (const Error& e) {
            QVERIFY2(std::string(e.what()).find("grips (15 mm at each end)") != std::string::npos, e.what());
        }
        page.testCombo()->setCurrentIndex(page.testCombo()->findData("bending"));  // bending: no grips
        page.spanSpin()->setValue(20.0);
        QVERIFY(!page.gripSpin()->isEnabled());
        QCOMPARE(page.inputs().protocol.grip_m, 0.0);
    }

    void rampReachesTheRunAsTheClisRampDoes() {
        // The field's minimum is `--ramp`'s default (one natural period, -1 in
        // the settings); 0 is a jump start; a run at 0.3 ramps as the CLI's does.
        auto w = makeWindow();
        SimulationPage& page = *w->simulationPage();
        smallBending(page);
        QCOMPARE(page.inputs().settings.rampFraction, -1.0);
        QCOMPARE(page.rampSpin()->text(), QString("one natural period"));
        page.rampSpin()->setValue(0.0);
        QCOMPARE(page.inputs().settings.rampFraction, 0.0);
        page.rampSpin()->setValue(0.3);
        QCOMPARE(page.inputs().settings.rampFraction, 0.3);
        page.runButton()->click();
        QVERIFY(waitForRun(page));
        const sim::DemRunReport direct = directSmallBending(0.3);
        QCOMPARE(page.result()->report.diagnostics.at("speed_ramp_s"), direct.diagnostics.at("speed_ramp_s"));
        QVERIFY(page.result()->report.test.curve.y == direct.test.curve.y);
        QVERIFY(directSmallBending().diagnostics.at("speed_ramp_s") != direct.diagnostics.at("speed_ramp_s"));
    }

    void sectionOfTheImagesPageBecomesTheSpecimen() {
        // A half annulus (outer 480 px = 4.8 mm, inner 280 px = 2.8 mm) at 10 µm/px:
        // the Images page's outline, offered to the Simulation page, must enclose
        // the analytic area π (R² − r²) / 2 = 23.876 mm² (shoelace formula on the
        // polygon the run gets; within 2 %: pixel outline, at most 512 vertices).
        cv::Mat img(900, 1200, CV_8U, cv::Scalar(30));
        cv::ellipse(img, cv::Point(600, 650), cv::Size(480, 480), 0, 180, 360, cv::Scalar(200), cv::FILLED);
        cv::ellipse(img, cv::Point(600, 650), cv::Size(280, 280), 0, 180, 360, cv::Scalar(30), cv::FILLED);
        auto w = makeWindow();
        SimulationPage& page = *w->simulationPage();
        QVERIFY(!page.hasSection());
        w->imagesPage()->analyseImage(img, imaging::PixelScale::fromMicrometres(10.0), "half-annulus");
        QVERIFY(w->jobs().waitForAll(60000));
        QVERIFY2(page.hasSection(), qPrintable(w->imagesPage()->findChild<QLabel*>("imageStatus")->text()));
        QCOMPARE(page.specimenCombo()->count(), 2);
        page.specimenCombo()->setCurrentIndex(1);
        const SimulationPage::Inputs in = page.inputs();
        const auto& poly = in.geometry.sectionPolygon_m;
        QVERIFY(poly.size() >= 3 && poly.size() <= 512);
        QCOMPARE(in.geometry.radius_m, 0.0);
        double twiceArea = 0, cy = 0, cz = 0;
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const auto& [y0, z0] = poly[i];
            const auto& [y1, z1] = poly[(i + 1) % poly.size()];
            const double cross = y0 * z1 - y1 * z0;
            twiceArea += cross;
            cy += (y0 + y1) * cross;
            cz += (z0 + z1) * cross;
        }
        const double area_mm2 = std::abs(twiceArea) / 2 * 1e6;
        const double expected = M_PI * (4.8 * 4.8 - 2.8 * 2.8) / 2;
        QVERIFY2(std::abs(area_mm2 - expected) < 0.02 * expected, qPrintable(QString::number(area_mm2)));
        // Centred on its centroid (the solver's section frame): centroid ≈ 0 (≪ 1 mm).
        QVERIFY(std::abs(cy / (3 * twiceArea)) < 0.05e-3 && std::abs(cz / (3 * twiceArea)) < 0.05e-3);
        QVERIFY(QString::fromStdString(in.geometry.radiusKind).contains("half-annulus"));
        // And a run on it: a short coarse tension of the U section, the same
        // as runDemTest given that polygon directly.
        page.testCombo()->setCurrentIndex(page.testCombo()->findData("tension"));
        page.lengthSpin()->setValue(20.0);
        page.endSpin()->setValue(0.2);
        page.qualityCombo()->setCurrentText("coarse");
        QVERIFY(page.run() != 0);
        QVERIFY(waitForRun(page));
        QVERIFY2(page.result() != nullptr, qPrintable(page.statusLabel()->text()));
        SpecimenGeometry g;
        g.length_m = 20e-3;
        g.sectionPolygon_m = poly;
        SimulationProtocol p;
        p.kind = TestKind::Tension;
        p.rateSi = 0.05 * 1e-3;
        p.endDisplacement = 0.2 * 1e-3;
        sim::DemRunSettings st;
        st.preset = "coarse";
        NullFeedback fb;
        const sim::DemRunReport direct = sim::runDemTest(sim::loadPreset("study-calibrated"), g, p, st, fb);
        QCOMPARE(page.result()->report.info.particles, direct.info.particles);
        QVERIFY(page.result()->report.test.curve.y == direct.test.curve.y);
        // A new study withdraws it.
        w->simulationPage()->setSectionFrom(nullptr);
        QVERIFY(!page.hasSection());
        QCOMPARE(page.specimenCombo()->count(), 1);
    }

    void overlayAndPngAfterAFinishedRun() {
        const fs::path dir = sampleStudy();
        auto w = makeWindow();
        QVERIFY(w->openStudy(dir));
        w->pages()->setCurrentWidget(w->simulationPage());
        SimulationPage& page = *w->simulationPage();
        // breakable-demo (preset 3): the bonds break, so the view has red segments.
        smallBending(page, 3);
        page.lengthSpin()->setValue(70.0);
        page.radiusSpin()->setValue(2.5);
        page.spanSpin()->setValue(50.0);
        page.endSpin()->setValue(0.0);
        QVERIFY(page.run() != 0);
        QVERIFY(waitForRun(page));
        QVERIFY(page.result() != nullptr);
        // The first measured bending test of the sample study.
        std::string testId;
        for (const auto& t : w->document().study().tests)
            if (t.kind == TestKind::Bending && !t.curve.empty()) {
                testId = t.id;
                break;
            }
        QVERIFY(!testId.empty());
        QVERIFY(page.setMeasuredTest(testId));
        const TestRecord* t = w->document().test(testId);
        double fm = 0;
        for (double y : t->curve.y) fm = std::max(fm, std::abs(y));
        const double fs_ = page.result()->report.test.features.at("peak_force_N");
        const double rf = std::abs(fm - fs_) / fm * 100.0;  // DESIGN.md section 1
        const QString text = page.similarityLabel()->text();
        QVERIFY2(text.contains(QString("R_f = %1 %").arg(rf, 0, 'f', 2)), qPrintable(text));
        QVERIFY2(text.contains("R_k = "), qPrintable(text));
        QTest::qWait(100);
        const QString file = QString::fromStdString((testRoot() / "page-simulation-run.png").string());
        QVERIFY(w->grab().save(file));
        QVERIFY(QImage(file).width() >= 1000);
        qInfo("%s broken bonds shown: %d", qPrintable(text), page.specimenView()->shownBrokenBonds());
    }
};

QTEST_MAIN(SimulationPageTest)
#include "simulation_test.moc"
