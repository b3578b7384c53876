#include "app/report/OverlayFigure.h"

#include <cmath>

#include <qcustomplot.h>

#include "app/report/FigureLayout.h"
#include "app/report/TestNumbers.h"
#include "core/Error.h"

namespace petiolab::app {

namespace {

QCPGraph* addCurve(QCustomPlot& plot, const Curve& c, const DisplayUnits& u, const QPen& pen, const QString& name) {
    auto* g = new QCPGraph(plot.xAxis, plot.yAxis);
    QVector<double> xs, ys;
    for (std::size_t i = 0; i < c.size(); ++i) {
        xs << std::abs(c.x[i]) * u.xFactor;
        ys << std::abs(c.y[i]) * u.yFactor;
    }
    g->setData(xs, ys, false);
    g->setPen(pen);
    g->setName(name);
    return g;
}

}  // namespace

OverlayItems drawOverlayFigure(QCustomPlot& plot, const CalibrationOverlay& o) {
    resetFigureLayout(plot, o.test + " (" + o.role + "): measured vs simulated at the calibrated optimum");
    TestKind kind = TestKind::Bending;  // a label of an older file: drawn as a force test
    try {
        kind = parseTestKind(o.test);
    } catch (const Error&) {
    }
    const DisplayUnits u = displayUnits(kind);
    OverlayItems items;
    if (!o.measured.empty())
        items.measured = addCurve(plot, o.measured, u, QPen(QColor(0, 90, 180), 1.6), "measured");
    if (!o.simulated.empty())
        items.simulated = addCurve(plot, o.simulated, u, QPen(QColor(220, 80, 0), 1.6, Qt::DashLine), "simulated (DEM)");
    finishCurvePlot(plot, u.xLabel, u.yLabel);
    return items;
}

}  // namespace petiolab::app
