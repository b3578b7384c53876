// Report figures shared with the GUI pages (issue 7): the grouped box chart
// and the section overlay picture.
// Box statistics: Hyndman & Fan (1996, Am. Stat. 50:361-365) type 7
// quantiles, Q(p) = x[j] + g (x[j+1] - x[j]) with h = (n-1) p + 1 (1-based),
// worked by hand below; Tukey's (1977) whiskers end at the furthest value
// within 1.5 IQR of the box.
#include <QtTest>

#include <qcustomplot.h>

#include "GuiTestStudy.h"
#include "app/report/GroupBoxChart.h"
#include "app/report/ReportExport.h"
#include "app/report/SectionOverlayDrawing.h"
#include "core/Error.h"
#include "core/StudyIO.h"
#include "imaging/SectionAnalyzer.h"
#include "imaging/SyntheticSectionGenerator.h"

using namespace petiolab;
using namespace petiolab::app;
using namespace petiolab::guitest;

class ReportFiguresTest : public QObject {
    Q_OBJECT
private slots:
    void boxStatisticsByHand() {
        // 1..10: h = 9p; Q1 = x(3.25) = 3.25, median = x(5.5) = 5.5, Q3 = x(7.75) = 7.75.
        const BoxStatistics a = boxStatistics({10, 9, 8, 7, 6, 5, 4, 3, 2, 1});
        QCOMPARE(a.n, 10);
        QCOMPARE(a.q1, 3.25);
        QCOMPARE(a.median, 5.5);
        QCOMPARE(a.q3, 7.75);
        QCOMPARE(a.lowerWhisker, 1.0);  // fences -3.5 and 14.5 hold every value
        QCOMPARE(a.upperWhisker, 10.0);
        QVERIFY(a.outliers.empty());
        // 1..10 and 30: h = 10p; Q1 = 3.5, median 6, Q3 = 8.5; IQR 5, upper
        // fence 16: 30 is an outlier, the whisker ends at 10.
        const BoxStatistics b = boxStatistics({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 30});
        QCOMPARE(b.q1, 3.5);
        QCOMPARE(b.median, 6.0);
        QCOMPARE(b.q3, 8.5);
        QCOMPARE(b.upperWhisker, 10.0);
        QCOMPARE(b.lowerWhisker, 1.0);
        QCOMPARE(b.outliers, std::vector<double>{30.0});
        // One value: everything is that value.
        const BoxStatistics c = boxStatistics({2.5});
        QCOMPARE(c.q1, 2.5);
        QCOMPARE(c.q3, 2.5);
        QVERIFY_THROWS_EXCEPTION(petiolab::Error, boxStatistics(std::vector<double>{}));
    }

    // The boxes hold the same tests as the analysis's group table: per group,
    // the values' count and mean are the group's n and mean.
    void boxChartGroupsAreTheAnalysisGroups() {
        const Study study = loadStudy(sampleStudy(), true);
        StudyAnalysisOptions o = analysisOptionsOf(study);
        o.analyseImages = false;
        NullFeedback quiet;
        const StudyAnalysisResult a = analyseStudy(study, o, quiet);
        QVERIFY(!a.groups.empty());
        for (const auto& g : a.groups) {
            const auto v = groupValues(a, g.quantity, g.testKind, g.part, g.moistureGroup, g.direction);
            QCOMPARE(static_cast<int>(v.size()), g.n);
            double sum = 0;
            for (double x : v) sum += x;
            QVERIFY2(std::abs(sum / g.n - g.mean) <= 1e-12 * std::max(1.0, std::abs(g.mean)),
                     qPrintable(QString::fromStdString(g.quantity + " " + g.part)));
        }
        QCustomPlot plot;
        plot.resize(640, 400);
        int groupsOfG = 0;
        for (const auto& g : a.groups) groupsOfG += g.quantity == "G_MPa" ? 1 : 0;
        QCOMPARE(drawGroupBoxChart(plot, a, "G_MPa", "torsion"), groupsOfG);
        // Tension and bending both report peak_force_N: the chart keeps them apart.
        int tension = 0;
        for (const auto& g : a.groups) tension += g.quantity == "peak_force_N" && g.testKind == "tension" ? 1 : 0;
        QCOMPARE(drawGroupBoxChart(plot, a, "peak_force_N", "tension"), tension);
        QVERIFY(plot.toPixmap(640, 400).save(QString::fromStdString((testRoot() / "box-chart-peak-force-tension.png").string())));
    }

    // The overlay picture: the centroid dot (yellow) sits at the section's
    // centroid, the outline (green) on the contour.
    void sectionOverlayDrawsTheResult() {
        imaging::SyntheticSectionOptions p;
        p.size = cv::Size(640, 480);
        const auto sample = imaging::SyntheticSectionGenerator::generate(p);
        NullFeedback quiet;
        const imaging::SectionResult r = imaging::SectionAnalyzer().analyze(
            sample.image, imaging::PixelScale::fromMicrometres(sample.truth.pixelSize_um), quiet, "synthetic");
        const QImage img = renderSectionOverlay(sample.image, r);
        QCOMPARE(img.width(), sample.image.cols);
        const QColor centre = img.pixelColor(static_cast<int>(std::lround(r.geometry.centroidPx.x)),
                                             static_cast<int>(std::lround(r.geometry.centroidPx.y)));
        QVERIFY2(centre.red() > 200 && centre.green() > 200 && centre.blue() < 80, qPrintable(centre.name()));
        const cv::Point2d q = r.contours.front().px[r.contours.front().px.size() / 2];
        const QColor edge = img.pixelColor(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
        QVERIFY2(edge.green() > 150 && edge.red() < 120, qPrintable(edge.name()));
        QVERIFY(img.save(QString::fromStdString((testRoot() / "section-overlay.png").string())));
    }
};

QTEST_MAIN(ReportFiguresTest)
#include "reportfigures_test.moc"
