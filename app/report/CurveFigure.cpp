#include "app/report/CurveFigure.h"

#include <algorithm>
#include <cmath>

#include <qcustomplot.h>

#include "app/report/ReportTable.h"
#include "core/TestKindTraits.h"

namespace petiolab::app {

CurveFigureItems drawCurveFigure(QCustomPlot& plot, const Curve& curve, const TestNumbers& n) {
    plot.clearItems();
    plot.clearGraphs();
    plot.clearPlottables();
    plot.legend->setVisible(false);
    CurveFigureItems items;
    const DisplayUnits u = displayUnits(n.kind);

    QVector<double> x, y;
    x.reserve(static_cast<int>(curve.size()));
    y.reserve(static_cast<int>(curve.size()));
    // The analysis works on |torque| (left and right twists alike); so does the figure.
    for (std::size_t i = 0; i < curve.size(); ++i) {
        x.push_back(std::abs(curve.x[i]) * u.xFactor);
        y.push_back(std::abs(curve.y[i]) * u.yFactor);
    }
    items.curve = plot.addGraph();
    items.curve->setData(x, y, true);
    items.curve->setPen(QPen(QColor(30, 30, 30), 1.2));
    items.curve->setName("measured");
    plot.xAxis->setLabel(QString::fromStdString(u.xLabel));
    plot.yAxis->setLabel(QString::fromStdString(u.yLabel));

    if (n.windowFrom && n.windowTo) {
        items.window = new QCPItemRect(&plot);
        items.window->setPen(Qt::NoPen);
        items.window->setBrush(QColor(70, 130, 220, 60));
        items.window->setSelectable(false);
        // y spans the whole axis rect whatever the zoom: only x is data.
        items.window->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
        items.window->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
        setWindowSpan(items, *n.windowFrom, *n.windowTo);
        items.window->setLayer("background");
    }
    if (n.slope && n.intercept && n.windowFrom && n.windowTo) {
        // An angular test's slope is per rad while x is in °, hence the conversion.
        const double perX = *n.slope / (traitsOf(n.kind).angular ? 180.0 / M_PI : 1.0);
        const double x0 = *n.windowFrom, x1 = *n.windowTo;
        items.fit = plot.addGraph();
        items.fit->setData(QVector<double>{x0, x1}, QVector<double>{*n.intercept + perX * x0, *n.intercept + perX * x1});
        items.fit->setPen(QPen(QColor(200, 40, 40), 2.0));
        items.fit->setName("linear fit");
    }
    if (n.peak && n.xAtPeak) {
        items.peak = new QCPItemTracer(&plot);
        items.peak->position->setCoords(*n.xAtPeak, *n.peak);
        items.peak->setStyle(QCPItemTracer::tsCircle);
        items.peak->setSize(9);
        items.peak->setPen(QPen(QColor(220, 120, 0), 2));
        auto* label = new QCPItemText(&plot);
        // 14 px above the marker, whatever the zoom.
        label->position->setType(QCPItemPosition::ptAbsolute);
        label->position->setParentAnchor(items.peak->position);
        label->position->setCoords(0, -14);
        label->setText(QString("peak %1 %2").arg(QString::fromStdString(formatNumber(*n.peak, 3)),
                                                QString::fromStdString(u.peakUnit)));
        label->setColor(QColor(180, 90, 0));
    }
    if (n.failureX) {
        items.failure = new QCPItemStraightLine(&plot);
        items.failure->point1->setCoords(*n.failureX, 0);
        items.failure->point2->setCoords(*n.failureX, 1);
        items.failure->setPen(QPen(QColor(150, 0, 150), 1.2, Qt::DashLine));
    }

    QString title = QString::fromStdString(n.testId + " — " + n.part + " / " + n.moistureGroup +
                                           (n.direction.empty() ? "" : " / " + n.direction));
    if (n.G_MPa) title += QString("   G = %1 MPa").arg(QString::fromStdString(formatNumber(*n.G_MPa, 4)));
    else if (n.slope) title += QString("   slope = %1 %2").arg(QString::fromStdString(formatNumber(*n.slope, 4)),
                                                               QString::fromStdString(u.slopeUnit));
    if (!n.error.empty()) title += QString::fromStdString("   (not analysed: " + n.error + ")");
    if (plot.plotLayout()->rowCount() < 2 || !qobject_cast<QCPTextElement*>(plot.plotLayout()->element(0, 0))) {
        plot.plotLayout()->insertRow(0);
        plot.plotLayout()->addElement(0, 0, new QCPTextElement(&plot, title, QFont("sans", 10, QFont::Bold)));
    } else {
        qobject_cast<QCPTextElement*>(plot.plotLayout()->element(0, 0))->setText(title);
    }
    plot.rescaleAxes();
    plot.xAxis->setRangeLower(0);
    plot.yAxis->setRangeLower(0);
    plot.yAxis->setRangeUpper(plot.yAxis->range().upper * 1.1);
    plot.replot();
    return items;
}

void setWindowSpan(CurveFigureItems& items, double from, double to) {
    if (items.window == nullptr) return;
    items.window->topLeft->setCoords(std::min(from, to), 0.0);
    items.window->bottomRight->setCoords(std::max(from, to), 1.0);
}

}  // namespace petiolab::app
