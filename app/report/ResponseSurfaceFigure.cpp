#include "app/report/ResponseSurfaceFigure.h"

#include <algorithm>
#include <cmath>

#include <qcustomplot.h>

#include "app/report/FigureLayout.h"
#include "app/report/QuadraticSurface.h"
#include "core/Error.h"

namespace petiolab::app {

namespace {

using nlohmann::json;

QString shortName(const std::string& name) {
    QString s = QString::fromStdString(name);
    s.replace("bond_", "");
    return s;
}

void message(QCustomPlot& plot, const std::string& text) {
    auto* t = new QCPItemText(&plot);
    t->position->setType(QCPItemPosition::ptAxisRectRatio);
    t->position->setCoords(0.5, 0.5);
    t->setText(QString::fromStdString(text));
    plot.replot();
}

// Marching squares on the colour map's grid: the segments of the level set
// as one QCPCurve with NaN breaks between segments.
void isoLine(QCustomPlot& plot, QCPColorMapData& d, double level, const QPen& pen) {
    const int nx = d.keySize(), ny = d.valueSize();
    QVector<double> xs, ys;
    auto cellX = [&](int i) { return d.keyRange().lower + i * (d.keyRange().size() / (nx - 1)); };
    auto cellY = [&](int j) { return d.valueRange().lower + j * (d.valueRange().size() / (ny - 1)); };
    auto cut = [&](double x0, double y0, double v0, double x1, double y1, double v1, QPointF& p) {
        if ((v0 < level) == (v1 < level)) return false;
        const double f = (level - v0) / (v1 - v0);
        p = QPointF(x0 + f * (x1 - x0), y0 + f * (y1 - y0));
        return true;
    };
    for (int i = 0; i + 1 < nx; ++i)
        for (int j = 0; j + 1 < ny; ++j) {
            const double x0 = cellX(i), x1 = cellX(i + 1), y0 = cellY(j), y1 = cellY(j + 1);
            const double a = d.cell(i, j), b = d.cell(i + 1, j), c = d.cell(i + 1, j + 1), e = d.cell(i, j + 1);
            QPointF p[4];
            int n = 0;
            if (cut(x0, y0, a, x1, y0, b, p[n])) ++n;
            if (cut(x1, y0, b, x1, y1, c, p[n])) ++n;
            if (cut(x1, y1, c, x0, y1, e, p[n])) ++n;
            if (n < 4 && cut(x0, y1, e, x0, y0, a, p[n])) ++n;
            for (int k = 0; k + 1 < n; k += 2) {
                xs << p[k].x() << p[k + 1].x() << qQNaN();
                ys << p[k].y() << p[k + 1].y() << qQNaN();
            }
        }
    if (xs.isEmpty()) return;
    auto* curve = new QCPCurve(plot.xAxis, plot.yAxis);
    QVector<double> t(xs.size());
    for (int i = 0; i < t.size(); ++i) t[i] = i;
    curve->setData(t, xs, ys, true);
    curve->setPen(pen);
    curve->removeFromLegend();
}

}  // namespace

ResponseSurfaceItems drawResponseSurface(QCustomPlot& plot, const CalibrationResults& r, const std::string& stage,
                                         const std::string& targetId, int xFactor, int yFactor, int gridSize) {
    ResponseSurfaceItems items;
    items.xFactor = xFactor;
    items.yFactor = yFactor;
    QCPAxisRect* rect = resetFigureLayout(plot, "Response surface of " + targetId + " (CCD quadratic)");
    try {
        const json* fit = r.fit(stage, "ccd", targetId);
        if (!fit) throw Error("the results hold no " + stage + " CCD fit of " + targetId);
        const json& st = r.stageJson(stage);
        // Log-scale factors are coded on log10 of their value: the axes say so.
        std::vector<fitting::FactorCoding> coding;
        std::vector<bool> logScale;
        for (const auto& c : st.value("ccd_coding", json::array()))
            coding.push_back({c.value("name", ""), c.value("low", -1.0), c.value("high", 1.0)});
        for (const auto& c : st.value("ccd_factors", json::array())) logScale.push_back(c.value("log_scale", false));
        const int k = static_cast<int>(coding.size());
        if (k < 2) throw Error("the CCD varied fewer than two factors");
        if (xFactor < 0 || yFactor < 0 || xFactor >= k || yFactor >= k || xFactor == yFactor)
            throw Error("choose two different CCD factors");
        const QuadraticSurface surface(*fit, coding);
        const double alpha = st.contains("ccd") && st["ccd"].contains("design") ? st["ccd"]["design"].value("alpha", 1.0) : 1.0;

        // The other factors at the optimum (coded); the centre when no solution.
        Eigen::VectorXd at = Eigen::VectorXd::Zero(k);
        const json solutions = st.contains("solutions") ? st["solutions"].value("solutions", json::array()) : json::array();
        if (!solutions.empty()) {
            const auto coded = solutions[0]["coded"].get<std::vector<double>>();
            for (int i = 0; i < k && i < static_cast<int>(coded.size()); ++i) at(i) = coded[static_cast<std::size_t>(i)];
            if (solutions[0].contains("predicted") && solutions[0]["predicted"].is_number())
                items.optimumPredicted = solutions[0]["predicted"].get<double>();
        }
        const auto& cx = coding[static_cast<std::size_t>(xFactor)];
        const auto& cy = coding[static_cast<std::size_t>(yFactor)];

        auto* map = new QCPColorMap(plot.xAxis, plot.yAxis);
        map->data()->setSize(gridSize, gridSize);
        map->data()->setRange(QCPRange(cx.toActual(-alpha), cx.toActual(alpha)), QCPRange(cy.toActual(-alpha), cy.toActual(alpha)));
        double lo = 1e300, hi = -1e300;
        for (int i = 0; i < gridSize; ++i)
            for (int j = 0; j < gridSize; ++j) {
                double key, value;
                map->data()->cellToCoord(i, j, &key, &value);
                Eigen::VectorXd x = at;
                x(xFactor) = cx.toCoded(key);
                x(yFactor) = cy.toCoded(value);
                const double y = surface.predictCoded(x);
                map->data()->setCell(i, j, y);
                lo = std::min(lo, y);
                hi = std::max(hi, y);
            }
        auto* scale = new QCPColorScale(&plot);
        plot.plotLayout()->addElement(1, 1, scale);
        scale->setType(QCPAxis::atRight);
        scale->axis()->setLabel(QString::fromStdString(targetId));
        map->setColorScale(scale);
        map->setGradient(QCPColorGradient::gpJet);
        map->setDataRange(QCPRange(lo, hi > lo ? hi : lo + 1));
        map->setInterpolate(true);
        auto* group = new QCPMarginGroup(&plot);
        rect->setMarginGroup(QCP::msBottom | QCP::msTop, group);
        scale->setMarginGroup(QCP::msBottom | QCP::msTop, group);
        items.map = map;

        // Iso-lines at eight levels, and the measured target bold.
        for (int l = 1; l <= 8; ++l) isoLine(plot, *map->data(), lo + (hi - lo) * l / 9.0, QPen(QColor(255, 255, 255, 150), 0.8));
        double target = std::numeric_limits<double>::quiet_NaN();
        for (const auto& t : r.json.value("targets", json::array()))
            if (t.value("id", "") == targetId) target = t.value("measured", target);
        if (std::isfinite(target) && target > lo && target < hi) {
            // Solid: the contour is many short segments, a dash pattern restarts on each.
            isoLine(plot, *map->data(), target, QPen(Qt::black, 2.0));
            auto* legendLine = new QCPGraph(plot.xAxis, plot.yAxis);
            legendLine->setPen(QPen(Qt::black, 2.0));
            legendLine->setName(QString("measured target %1").arg(target, 0, 'g', 4));
        }

        // CCD design points, from the stage table (coded columns -> actual).
        if (const CalibrationStageTable* s = r.stage(stage + "_ccd")) {
            const int ix = s->column(cx.name + "_coded"), iy = s->column(cy.name + "_coded");
            if (ix >= 0 && iy >= 0) {
                auto* pts = new QCPGraph(plot.xAxis, plot.yAxis);
                QVector<double> xs, ys;
                for (const auto& row : s->values) {
                    xs << cx.toActual(row[static_cast<std::size_t>(ix)]);
                    ys << cy.toActual(row[static_cast<std::size_t>(iy)]);
                }
                pts->setData(xs, ys);
                pts->setLineStyle(QCPGraph::lsNone);
                pts->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, Qt::black, Qt::white, 7));
                pts->setName("CCD design points");
                items.designPoints = pts;
            }
        }
        items.optimumX = cx.toActual(at(xFactor));
        items.optimumY = cy.toActual(at(yFactor));
        auto* opt = new QCPGraph(plot.xAxis, plot.yAxis);
        opt->setData(QVector<double>{items.optimumX}, QVector<double>{items.optimumY});
        opt->setLineStyle(QCPGraph::lsNone);
        opt->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssStar, QPen(Qt::black, 2), QBrush(Qt::yellow), 16));
        opt->setName("optimum");
        items.optimum = opt;

        auto axisName = [&](int i, const std::string& name) {
            const bool lg = i < static_cast<int>(logScale.size()) && logScale[static_cast<std::size_t>(i)];
            return lg ? "log10 " + shortName(name).toStdString() : shortName(name).toStdString();
        };
        plot.xAxis->setLabel(QString::fromStdString(axisName(xFactor, cx.name)));
        plot.yAxis->setLabel(QString::fromStdString(axisName(yFactor, cy.name)));
        plot.xAxis->setRange(map->data()->keyRange());
        plot.yAxis->setRange(map->data()->valueRange());
        plot.legend->setVisible(true);
        plot.legend->setBrush(QColor(255, 255, 255, 200));
        plot.replot();
    } catch (const std::exception& e) {
        items.error = e.what();
        message(plot, "No response surface: " + items.error);
    }
    return items;
}

}  // namespace petiolab::app
