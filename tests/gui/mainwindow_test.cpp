// Widget tests of petiolab-gui in Qt's offscreen platform (issue 7, "Done when").
// Reference values come from the hand-worked study of GuiTestStudy.h
// (G = L b / K = 70 × 6.7 / 350 = 1.34 MPa, Zhang et al. 2025's modulus) and
// from the analytic area of a half annulus; "the numbers the CLI prints" are
// those of analysisToJson(), which `petiolab study analyse --json` prints.
#include <QtTest>
#include <QUndoStack>
#include <QComboBox>

#include <QCheckBox>
#include <QGraphicsView>
#include <QLabel>
#include <QMouseEvent>
#include <QPushButton>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTimer>
#include <opencv2/imgproc.hpp>
#include <qcustomplot.h>

#include "GuiTestStudy.h"
#include "app/gui/CalibrationPage.h"
#include "app/gui/CurvesPage.h"
#include "app/gui/ImagesPage.h"
#include "app/gui/JobDock.h"
#include "app/gui/JobManager.h"
#include "app/gui/MainWindow.h"
#include "app/gui/SimulationPage.h"
#include "app/gui/StudyDocument.h"
#include "app/report/ReportExport.h"
#include "app/report/ReportTable.h"
#include "app/workflow/AnalysisTables.h"
#include "core/AtomicFile.h"
#include "core/StudyIO.h"

using namespace petiolab;
using namespace petiolab::app;
using namespace petiolab::guitest;
namespace fs = std::filesystem;

namespace {

// Waits (event loop turning) until the document's analysis is in.
bool waitForAnalysis(MainWindow& w, int timeoutMs = 60000) {
    QElapsedTimer t;
    t.start();
    while ((w.document().analysisPending() || !w.document().analysis()) && t.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return w.document().analysis() != nullptr && !w.document().analysisPending();
}

int column(const QTableWidget& t, const QString& header) {
    for (int c = 0; c < t.columnCount(); ++c)
        if (t.horizontalHeaderItem(c) && t.horizontalHeaderItem(c)->text() == header) return c;
    return -1;
}

QString cellOf(const QTableWidget& t, const QString& testId, const QString& header) {
    const int c = column(t, header);
    for (int r = 0; r < t.rowCount(); ++r)
        if (t.item(r, 0) && t.item(r, 0)->text() == testId) return t.item(r, c) ? t.item(r, c)->text() : QString();
    return QString();
}

double modulusOnPage(MainWindow& w, const std::string& testId) {
    return cellOf(*w.curvesPage()->testsTable(), QString::fromStdString(testId), "G_MPa").toDouble();
}

std::unique_ptr<MainWindow> makeWindow() {
    auto w = std::make_unique<MainWindow>();
    w->setInteractive(false);
    w->unsavedPolicy = [] { return MainWindow::SaveChoice::Discard; };
    w->recoveryPolicy = [] { return false; };
    w->resize(1280, 860);
    w->show();
    return w;
}

void mouse(QWidget* target, QEvent::Type type, QPointF pos, Qt::MouseButtons buttons) {
    QMouseEvent e(type, pos, target->mapToGlobal(pos), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton,
                  buttons, Qt::NoModifier);
    QCoreApplication::sendEvent(target, &e);
}

}  // namespace

class MainWindowTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);  // QSettings of the tests stay apart
        QCoreApplication::setOrganizationName("PetioLabTest");
        QCoreApplication::setApplicationName("petiolab-gui-test");
    }

    void handStudyShowsHandWorkedModulus() {
        const fs::path dir = writeHandStudy("hand-open");
        auto w = makeWindow();
        QVERIFY(w->openStudy(dir));
        QVERIFY(waitForAnalysis(*w));
        // Automatic window: the detection's 0.5 % relative allowance lets it
        // run a little into the softening, so G is b's within 1 %.
        QVERIFY(std::abs(modulusOnPage(*w, "T1") - kG_MPa) < 0.01 * kG_MPa);
        QVERIFY(std::abs(modulusOnPage(*w, "T2") - kG_MPa) < 0.01 * kG_MPa);
        // A window inside the linear part (grid points 0.5°..29.5°): the slope
        // is exactly b, so G = 70 × 6.7 / 350 = 1.34 MPa.
        w->curvesPage()->showTest("T1");
        w->curvesPage()->commitWindow(0.25, 29.75);
        QVERIFY(waitForAnalysis(*w));
        QCOMPARE(modulusOnPage(*w, "T1"), kG_MPa);
        QVERIFY(w->curvesPage()->numbersLabel()->text().contains("G = 1.34 MPa"));
        QVERIFY(w->curvesPage()->figureItems().window != nullptr);
        QVERIFY(w->curvesPage()->figureItems().peak != nullptr);
        QVERIFY(w->curvesPage()->figureItems().failure != nullptr);
    }

    void sampleStudyPagesShowWhatTheCliPrints() {
        const fs::path dir = sampleStudy();
        auto w = makeWindow();
        QVERIFY(w->openStudy(dir));
        QVERIFY(waitForAnalysis(*w, 120000));
        // The CLI path: load, analyse with the study's saved options, print JSON.
        const Study study = loadStudy(dir);
        NullFeedback fb;
        const nlohmann::json cli = analysisToJson(analyseStudy(study, analysisOptionsOf(study), fb));
        const QTableWidget& table = *w->curvesPage()->testsTable();
        QCOMPARE(table.rowCount(), static_cast<int>(study.tests.size()));
        int moduli = 0;
        const nlohmann::json tests = cli.contains("tests") ? cli["tests"] : nlohmann::json::array();
        QVERIFY(tests.is_array() && !tests.empty());
        for (const auto& t : tests) {
            const std::string id = t.value("test", t.value("id", std::string()));
            QVERIFY2(!id.empty(), t.dump().c_str());
            if (!t.contains("G_MPa") || !t["G_MPa"].is_number()) continue;
            const QString shown = cellOf(table, QString::fromStdString(id), "G_MPa");
            QCOMPARE(shown, QString::fromStdString(formatNumber(t["G_MPa"].get<double>())));
            ++moduli;
        }
        QVERIFY2(moduli > 0, "the sample study has torsion moduli");
        // Group rows: one per group the CLI reports.
        QCOMPARE(w->curvesPage()->groupsTable()->rowCount(), static_cast<int>(w->document().analysis()->groups.size()));
        // The Images page lists the section results the CLI reports (one per
        // analysed image), with nothing pressed: same images, same areas.
        const nlohmann::json sections = cli.value("sections", nlohmann::json::object());
        QVERIFY(!sections.empty());
        const QTableWidget& images = *w->imagesPage()->resultsTable();
        QCOMPARE(images.rowCount(), static_cast<int>(sections.size()));
        for (const auto& [key, rec] : sections.items()) {
            const std::string id = rec.at("image_id").get<std::string>();
            const QString shown = cellOf(images, QString::fromStdString(id), "area_mm2");
            QVERIFY2(!shown.isEmpty() && shown != "–", id.c_str());
            QCOMPARE(shown, QString::fromStdString(formatNumber(rec.at("area_mm2").get<double>(), 5)));
        }
        // And the first image with its overlay, still with nothing pressed: the
        // page's result is that image's, with the area the CLI stored for it.
        QVERIFY(w->jobs().waitForAll(120000));
        const imaging::SectionResult* shownSection = w->imagesPage()->result();
        QVERIFY(shownSection != nullptr);
        QVERIFY(w->imagesPage()->view()->scene()->items().size() > 1);  // the image and its layers
        const std::string firstImage = study.images.front().id;
        bool matched = false;
        for (const auto& [key, rec] : sections.items())
            if (rec.at("image_id").get<std::string>() == firstImage) {
                QVERIFY(std::abs(shownSection->geometry.area * 1e6 - rec.at("area_mm2").get<double>()) <
                        1e-9 * rec.at("area_mm2").get<double>());
                matched = true;
            }
        QVERIFY2(matched, firstImage.c_str());
    }

    void draggingWindowChangesModulusAndUndoRestores() {
        const fs::path dir = writeHandStudy("hand-drag");
        auto w = makeWindow();
        QVERIFY(w->openStudy(dir));
        QVERIFY(waitForAnalysis(*w));
        CurvesPage* page = w->curvesPage();
        page->showTest("T1");
        const double before = modulusOnPage(*w, "T1");
        QVERIFY(std::abs(before - kG_MPa) < 0.01 * kG_MPa);

        // A real drag with the mouse: grab the right edge of the shaded window
        // and pull it into the softening part.
        QCustomPlot* plot = page->curvePlot();
        plot->replot();
        const CurveFigureItems& items = page->figureItems();
        QVERIFY(items.window != nullptr);
        const double right = items.window->bottomRight->coords().x();
        const double y = plot->yAxis->coordToPixel(plot->yAxis->range().center());
        const QPointF grab(plot->xAxis->coordToPixel(right), y);
        const QPointF drop(plot->xAxis->coordToPixel(50.0), y);
        mouse(plot, QEvent::MouseButtonPress, grab, Qt::LeftButton);
        mouse(plot, QEvent::MouseMove, (grab + drop) / 2, Qt::LeftButton);
        mouse(plot, QEvent::MouseMove, drop, Qt::LeftButton);
        mouse(plot, QEvent::MouseButtonRelease, drop, Qt::NoButton);
        QCOMPARE(w->document().undoStack().count(), 1);
        QVERIFY(waitForAnalysis(*w));
        const double dragged = modulusOnPage(*w, "T1");
        QVERIFY2(dragged < before - 0.01, qPrintable(QString::number(dragged)));

        // An exact window: first/last grid points 35.5° and 45°; hand slope
        // b − c (θf + θl − 2 θ1), G = L b / K.
        page->commitWindow(35.25, 45.25);
        QVERIFY(waitForAnalysis(*w));
        const double expected = kLength_mm * handWindowSlope(35.5, 45.0) / kK_mm4;
        QVERIFY2(std::abs(modulusOnPage(*w, "T1") - expected) < 1e-3 * expected,
                 qPrintable(QString("%1 vs %2").arg(modulusOnPage(*w, "T1")).arg(expected)));
        QVERIFY(page->numbersLabel()->text().contains("set by hand"));
        // The other test keeps its modulus.
        QCOMPARE(modulusOnPage(*w, "T2"), before);

        w->document().undoStack().undo();
        QVERIFY(waitForAnalysis(*w));
        QCOMPARE(modulusOnPage(*w, "T1"), dragged);
        w->document().undoStack().undo();
        QVERIFY(waitForAnalysis(*w));
        QCOMPARE(modulusOnPage(*w, "T1"), before);
        QVERIFY(!w->document().isModified());
        w->document().undoStack().redo();
        QVERIFY(waitForAnalysis(*w));
        QCOMPARE(modulusOnPage(*w, "T1"), dragged);
    }

    // The Images page's analysis options are parameters: a changed threshold
    // method is one undo step, and undo puts the previous method back.
    void imageAnalysisOptionsAreUndoable() {
        auto w = makeWindow();
        QComboBox* method = w->imagesPage()->thresholdCombo();
        QUndoStack& undo = w->document().undoStack();
        undo.clear();
        const int before = method->currentIndex();
        const int after = before == 0 ? 1 : 0;
        method->setCurrentIndex(after);
        emit method->activated(after);
        QCoreApplication::processEvents();
        QCOMPARE(undo.count(), 1);
        undo.undo();
        QCOMPARE(method->currentIndex(), before);
        undo.redo();
        QCOMPARE(method->currentIndex(), after);
    }

    void saveReopenComparesEqual() {
        const fs::path dir = writeHandStudy("hand-save");
        auto w = makeWindow();
        QVERIFY(w->openStudy(dir));
        QVERIFY(waitForAnalysis(*w));
        w->curvesPage()->commitWindow(35.25, 45.25);
        QVERIFY(waitForAnalysis(*w));
        QVERIFY(w->document().isModified());
        QVERIFY(w->saveStudy());
        QVERIFY(!w->document().isModified());
        const nlohmann::json saved = toJson(w->document().study());
        const double g = modulusOnPage(*w, "T1");

        auto again = makeWindow();
        QVERIFY(again->openStudy(dir));
        QVERIFY(waitForAnalysis(*again));
        QCOMPARE(QString::fromStdString(toJson(again->document().study()).dump()), QString::fromStdString(saved.dump()));
        QCOMPARE(modulusOnPage(*again, "T1"), g);  // the saved window, reproduced
        // And the CLI path reads the same window from the file.
        const Study s = loadStudy(dir);
        QCOMPARE(analysisOptionsOf(s).windowOverrides.size(), std::size_t(1));
    }

    void corruptStudyOpensWithClearMessageAndNothingOverwritten() {
        const fs::path good = writeHandStudy("hand-before-corrupt");
        const fs::path bad = testRoot() / "corrupt";
        fs::remove_all(bad);
        fs::create_directories(bad);
        const std::string broken = "{\n  \"schema_version\": 1,\n  \"title\": \"x\",\n  \"specimens\": [ {\"id\": }\n";
        writeFileAtomically(bad / "study.json", broken);
        auto w = makeWindow();
        QVERIFY(w->openStudy(good));
        QVERIFY(waitForAnalysis(*w));
        QVERIFY(!w->openStudy(bad));
        QVERIFY2(w->lastError().contains("study.json"), qPrintable(w->lastError()));
        QVERIFY2(w->lastError().contains(":4"), qPrintable(w->lastError()));  // names the line
        QCOMPARE(readFile(bad / "study.json"), broken);
        QVERIFY(!fs::exists(StudyDocument::autosavePath(bad)));
        // The study that was open stays open and unchanged.
        QCOMPARE(w->document().folder(), good);
        QVERIFY(std::abs(modulusOnPage(*w, "T1") - kG_MPa) < 0.01 * kG_MPa);
    }

    void unsavedChangesPromptCanCancel() {
        const fs::path dir = writeHandStudy("hand-prompt");
        auto w = makeWindow();
        QVERIFY(w->openStudy(dir));
        QVERIFY(waitForAnalysis(*w));
        w->curvesPage()->commitWindow(35.25, 45.25);
        int asked = 0;
        w->unsavedPolicy = [&asked] {
            ++asked;
            return MainWindow::SaveChoice::Cancel;
        };
        QVERIFY(!w->openStudy(writeHandStudy("hand-other")));
        QCOMPARE(asked, 1);
        QCOMPARE(w->document().folder(), dir);
        QVERIFY(w->document().isModified());
        QVERIFY(!w->close());  // closing asks too, and stays open on Cancel
        QCOMPARE(asked, 2);
        w->unsavedPolicy = [] { return MainWindow::SaveChoice::Discard; };
    }

    void autosaveIsRecoveredAfterACrash() {
        const fs::path dir = writeHandStudy("hand-crash");
        {
            auto w = makeWindow();
            QVERIFY(w->openStudy(dir));
            QVERIFY(waitForAnalysis(*w));
            w->curvesPage()->commitWindow(35.25, 45.25);
            w->document().writeAutosave();
            QVERIFY(StudyDocument::hasRecovery(dir));
            // "Crash": the window goes away without closeEvent, saving nothing.
            w->hide();
        }
        QVERIFY(StudyDocument::hasRecovery(dir));
        QVERIFY(!loadStudy(dir).results.contains("window_overrides"));  // study.json untouched
        auto w = makeWindow();
        w->recoveryPolicy = [] { return true; };
        QVERIFY(w->openStudy(dir));
        QVERIFY(waitForAnalysis(*w));
        QVERIFY(w->document().isModified());
        const double expected = kLength_mm * handWindowSlope(35.5, 45.0) / kK_mm4;
        QVERIFY(std::abs(modulusOnPage(*w, "T1") - expected) < 1e-3 * expected);
        QVERIFY(w->saveStudy());
        QVERIFY(!StudyDocument::hasRecovery(dir));
    }

    void eventLoopTurnsDuringLongJobAndCancelIsClean() {
        auto w = makeWindow();
        int ticks = 0;
        QTimer timer;
        connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
        timer.start(10);
        // A job that works ~1.5 s on its worker while the GUI thread waits.
        const int id = w->jobs().start("busy", [](Feedback& fb) {
            QElapsedTimer t;
            t.start();
            while (t.elapsed() < 1500) {
                fb.throwIfCancelled();
                fb.setProgress(t.elapsed() / 1500.0);
                QThread::msleep(5);
            }
        });
        QVERIFY(w->jobs().waitForAll());
        QCOMPARE(w->jobs().job(id)->state, JobManager::State::Done);
        QVERIFY2(ticks > 30, qPrintable(QString::number(ticks)));

        const int cancelled = w->jobs().start("to cancel", [](Feedback& fb) {
            for (;;) {
                fb.throwIfCancelled();
                QThread::msleep(5);
            }
        });
        QTest::qWait(50);
        // The dock's cancel button of that job.
        auto* button = w->jobDock()->findChild<QPushButton*>(QString("cancel%1").arg(cancelled));
        QVERIFY(button != nullptr);
        button->click();
        QVERIFY(w->jobs().waitForAll(5000));
        QCOMPARE(w->jobs().job(cancelled)->state, JobManager::State::Cancelled);
    }

    void largeImageAnalysisKeepsWindowResponsive() {
        // A 4096 × 3072 half annulus (the U of a petiole, opening down),
        // outer radius 1200 px, inner 700 px, at 5 µm/px. Analytic area
        // π (R² − r²) / 2 = π (1200² − 700²) / 2 px².
        cv::Mat img(3072, 4096, CV_8U, cv::Scalar(30));
        const cv::Point c(2048, 1800);
        cv::ellipse(img, c, cv::Size(1200, 1200), 0, 180, 360, cv::Scalar(200), cv::FILLED);
        cv::ellipse(img, c, cv::Size(700, 700), 0, 180, 360, cv::Scalar(30), cv::FILLED);
        const double px_mm = 5e-3;
        const double areaExpected = M_PI * (1200.0 * 1200.0 - 700.0 * 700.0) / 2.0 * px_mm * px_mm;

        auto w = makeWindow();
        w->pages()->setCurrentWidget(w->imagesPage());
        // The window's first layout and paint (fonts, styles) happen once, before
        // any analysis: let them pass so the gaps below are the analysis's.
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        QTest::qWait(300);
        // Responsive = no long stall of the event loop: the longest gap
        // between 10 ms timer ticks stays under 300 ms (the machine may be
        // loaded, so the tick rate itself is not asserted). Measured on a
        // 2-core machine at load 5: 80-110 ms; with the overlay images built on
        // the GUI thread (before SectionOverlay's prepare/add split) the result
        // alone stalled it for about 1.4 s.
        int ticks = 0;
        qint64 maxGap = 0;
        QElapsedTimer sinceTick;
        sinceTick.start();
        QTimer timer;
        connect(&timer, &QTimer::timeout, [&] {
            ++ticks;
            maxGap = std::max(maxGap, sinceTick.restart());
        });
        timer.start(10);
        QElapsedTimer elapsed;
        elapsed.start();
        w->imagesPage()->analyseImage(img, imaging::PixelScale::fromMicrometres(5.0), "synthetic-U");
        QVERIFY(w->jobs().waitForAll(120000));
        const double ms = static_cast<double>(elapsed.elapsed());
        QVERIFY(w->imagesPage()->result() != nullptr);
        const QString info = QString("%1 ticks in %2 ms, longest gap %3 ms").arg(ticks).arg(ms).arg(maxGap);
        qInfo("%s", qPrintable(info));
        QVERIFY2(ticks > 10 && maxGap < 300, qPrintable(info));
        const double area_mm2 = w->imagesPage()->result()->geometry.area * 1e6;
        QVERIFY2(std::abs(area_mm2 - areaExpected) < 0.01 * areaExpected,
                 qPrintable(QString("%1 vs %2").arg(area_mm2).arg(areaExpected)));
        QVERIFY(w->imagesPage()->resultsTable()->rowCount() >= 1);
        w->imagesPage()->view()->viewport()->update();
        w->grab().save(QString::fromStdString((testRoot() / "page-images.png").string()));
    }

    void pagesRenderToPng() {
        const fs::path dir = sampleStudy();
        auto w = makeWindow();
        QVERIFY(w->openStudy(dir));
        QVERIFY(waitForAnalysis(*w, 120000));
        // One name per page: the sanitizer build found this list one short
        // (an index past its end) once the Diagnosis page was added.
        const std::vector<std::string> names = {"curves", "images", "simulation", "calibration", "diagnosis"};
        QCOMPARE(w->pages()->count(), static_cast<int>(names.size()));
        for (int i = 0; i < w->pages()->count(); ++i) {
            w->pages()->setCurrentIndex(i);
            QTest::qWait(50);
            const QString file = QString::fromStdString((testRoot() / ("page-" + names[static_cast<std::size_t>(i)] +
                                                                        (i == 1 ? "-sample" : "") + ".png")).string());
            QVERIFY(w->grab().save(file));
            QVERIFY(QImage(file).width() >= 1000);
        }
        // Before a calibration: the stiffness stage's planned designs over S_n, S_t
        // and the contact modulus, a 2^3 factorial and a CCD of 8 + 6 axial + 6 centre.
        QVERIFY(w->calibrationPage()->screeningTable()->rowCount() == 8);
        QVERIFY(w->calibrationPage()->ccdTable()->rowCount() == 20);
    }
};

QTEST_MAIN(MainWindowTest)
#include "mainwindow_test.moc"
