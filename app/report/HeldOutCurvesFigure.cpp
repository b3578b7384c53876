#include "app/report/HeldOutCurvesFigure.h"

#include <qcustomplot.h>

#include "app/report/FigureLayout.h"
#include "app/report/TestNumbers.h"
#include "core/TestRecord.h"

namespace petiolab::app {

namespace {

// One curve of the entry ({"x_si": [...], "y_si": [...]}), scaled to lab
// units; nullptr when it has no point.
QCPGraph* addCurve(QCustomPlot& plot, const nlohmann::json& curve, const DisplayUnits& u, const QPen& pen,
                   const QString& name) {
    if (!curve.is_object()) return nullptr;
    const auto xs = curve.value("x_si", nlohmann::json::array()), ys = curve.value("y_si", nlohmann::json::array());
    QVector<double> x, y;
    for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i)
        if (xs[i].is_number() && ys[i].is_number()) {
            x << xs[i].get<double>() * u.xFactor;
            y << ys[i].get<double>() * u.yFactor;
        }
    if (x.isEmpty()) return nullptr;
    auto* g = new QCPGraph(plot.xAxis, plot.yAxis);
    g->setData(x, y, false);
    g->setPen(pen);
    g->setName(name);
    return g;
}

}  // namespace

std::string heldOutCurveLabel(const nlohmann::json& e) {
    if (!e.is_object()) return "";
    return e.value("group", std::string("?")) + " (held out: " + e.value("fold", std::string("?")) + ")";
}

HeldOutCurveItems drawHeldOutCurves(QCustomPlot& plot, const nlohmann::json& e) {
    const bool any = e.is_object() && e.contains("group");
    resetFigureLayout(plot, any ? heldOutCurveLabel(e) + ": measured, calibrated, refitted with " +
                                      e.value("effect", std::string("the effect"))
                                : std::string("Held-out curves"));
    HeldOutCurveItems items;
    if (!any) {
        plot.replot();
        return items;
    }
    TestKind kind = TestKind::Tension;
    try {
        kind = parseTestKind(e.value("kind", std::string("tension")));
    } catch (const std::exception&) {
        // an unknown kind is drawn in tension's units rather than not at all
    }
    const DisplayUnits u = displayUnits(kind);
    items.measured = addCurve(plot, e.value("measured", nlohmann::json()), u, QPen(QColor(0, 90, 180), 1.6), "measured (lab)");
    items.baseline = addCurve(plot, e.value("baseline", nlohmann::json()), u, QPen(QColor(120, 120, 120), 1.4, Qt::DashLine),
                              "calibrated model");
    items.withEffect = addCurve(plot, e.value("with_effect", nlohmann::json()), u, QPen(QColor(220, 80, 0), 1.6),
                                QString::fromStdString("refitted with " + e.value("effect", std::string("the effect"))));
    finishCurvePlot(plot, u.xLabel, u.yLabel);
    return items;
}

}  // namespace petiolab::app
