#include "app/report/GroupBoxChart.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <qcustomplot.h>

#include "core/Error.h"

namespace petiolab::app {

namespace {

double quantile7(const std::vector<double>& sorted, double p) {
    const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

int levelRank(const std::string& s) {
    static const std::vector<std::string> order{"tip", "middle", "end", "I", "II", "III", "left", "right"};
    const auto it = std::find(order.begin(), order.end(), s);
    return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

bool levelLess(const std::string& a, const std::string& b) {
    const int ra = levelRank(a), rb = levelRank(b);
    return ra != rb ? ra < rb : a < b;
}

}  // namespace

BoxStatistics boxStatistics(std::vector<double> v) {
    if (v.empty()) throw Error("box statistics of no values");
    std::sort(v.begin(), v.end());
    BoxStatistics b;
    b.n = static_cast<int>(v.size());
    b.q1 = quantile7(v, 0.25);
    b.median = quantile7(v, 0.5);
    b.q3 = quantile7(v, 0.75);
    const double iqr = b.q3 - b.q1;
    const double lowFence = b.q1 - 1.5 * iqr, highFence = b.q3 + 1.5 * iqr;
    b.lowerWhisker = b.q1;
    b.upperWhisker = b.q3;
    for (double x : v) {
        if (x < lowFence || x > highFence) {
            b.outliers.push_back(x);
            continue;
        }
        b.lowerWhisker = std::min(b.lowerWhisker, x);
        b.upperWhisker = std::max(b.upperWhisker, x);
    }
    return b;
}

std::optional<double> groupQuantityValue(const TestAnalysis& t, const std::string& q) {
    // The same expressions as the study analysis's group statistics.
    if (q == "G_MPa") return t.G_Pa ? std::optional<double>(*t.G_Pa * 1e-6) : std::nullopt;
    if (q == "peak_torque_Nmm") return t.torsion ? std::optional<double>(t.torsion->peakTorque_Nm() * 1e3) : std::nullopt;
    if (q == "slope_Nmm_per_rad")
        return t.torsion ? std::optional<double>(t.torsion->slope_Nm_per_rad() * 1e3) : std::nullopt;
    if (q == "peak_force_N") return t.force ? std::optional<double>(t.force->peakForce_N()) : std::nullopt;
    if (q == "stiffness_N_per_mm")
        return t.force ? std::optional<double>(t.force->stiffness_N_per_m() * 1e-3) : std::nullopt;
    return std::nullopt;
}

std::vector<double> groupValues(const StudyAnalysisResult& a, const std::string& quantity, const std::string& testKind,
                                const std::string& part, const std::string& moisture, const std::string& direction) {
    std::vector<double> out;
    for (const auto& t : a.tests) {
        if (toString(t.kind) != testKind || t.part != part || t.moistureGroup != moisture) continue;
        if (!direction.empty() && t.direction != direction) continue;
        if (auto v = groupQuantityValue(t, quantity)) out.push_back(*v);
    }
    return out;
}

int drawGroupBoxChart(QCustomPlot& plot, const StudyAnalysisResult& a, const std::string& quantity,
                      const std::string& testKind) {
    plot.clearPlottables();
    plot.clearItems();
    // The groups the analysis formed for this quantity: their keys decide
    // whether direction splits them.
    std::vector<std::string> categories, moistures;
    std::map<std::pair<std::string, std::string>, const GroupRow*> cell;
    for (const auto& g : a.groups) {
        if (g.quantity != quantity || g.testKind != testKind) continue;
        const std::string category = g.part + (g.direction.empty() ? "" : " / " + g.direction);
        if (std::find(categories.begin(), categories.end(), category) == categories.end()) categories.push_back(category);
        if (std::find(moistures.begin(), moistures.end(), g.moistureGroup) == moistures.end())
            moistures.push_back(g.moistureGroup);
        cell[{category, g.moistureGroup}] = &g;
    }
    std::stable_sort(categories.begin(), categories.end(), [](const std::string& x, const std::string& y) {
        const auto px = x.substr(0, x.find(" / ")), py = y.substr(0, y.find(" / "));
        return px != py ? levelLess(px, py) : x < y;
    });
    std::stable_sort(moistures.begin(), moistures.end(), levelLess);
    static const QColor palette[] = {QColor(230, 159, 0), QColor(86, 180, 233), QColor(0, 158, 115),
                                     QColor(204, 121, 167), QColor(213, 94, 0), QColor(0, 114, 178)};
    const double slot = 0.8 / static_cast<double>(std::max<std::size_t>(1, moistures.size()));
    int drawn = 0;
    double lo = 1e300, hi = -1e300;
    for (std::size_t m = 0; m < moistures.size(); ++m) {
        const QColor c = palette[m % 6];
        auto* boxes = new QCPStatisticalBox(plot.xAxis, plot.yAxis);
        boxes->setName(QString::fromStdString("moisture " + moistures[m]));
        boxes->setWidth(slot * 0.8);
        boxes->setWhiskerWidth(slot * 0.4);
        QColor fill = c;
        fill.setAlpha(90);
        boxes->setBrush(fill);
        boxes->setPen(QPen(c.darker(150), 1.2));
        boxes->setMedianPen(QPen(c.darker(200), 2.0));
        boxes->setOutlierStyle(QCPScatterStyle(QCPScatterStyle::ssCross, c.darker(150), 6));
        auto* points = new QCPGraph(plot.xAxis, plot.yAxis);
        points->setLineStyle(QCPGraph::lsNone);
        points->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, c.darker(170), 4));
        points->removeFromLegend();
        QVector<double> px, py;
        for (std::size_t k = 0; k < categories.size(); ++k) {
            const auto it = cell.find({categories[k], moistures[m]});
            if (it == cell.end()) continue;
            const GroupRow& g = *it->second;
            const auto values = groupValues(a, quantity, testKind, g.part, g.moistureGroup, g.direction);
            if (values.empty()) continue;
            const BoxStatistics b = boxStatistics(values);
            const double key = static_cast<double>(k + 1) + (static_cast<double>(m) - (moistures.size() - 1) / 2.0) * slot;
            boxes->addData(key, b.lowerWhisker, b.q1, b.median, b.q3, b.upperWhisker,
                           QVector<double>(b.outliers.begin(), b.outliers.end()));
            // Points spread evenly across the box (no randomness: same figure every time).
            for (std::size_t i = 0; i < values.size(); ++i) {
                const double spread = values.size() > 1 ? (static_cast<double>(i) / (values.size() - 1) - 0.5) : 0.0;
                px << key + spread * slot * 0.5;
                py << values[i];
                lo = std::min(lo, values[i]);
                hi = std::max(hi, values[i]);
            }
            ++drawn;
        }
        points->setData(px, py);
    }
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    for (std::size_t k = 0; k < categories.size(); ++k)
        ticker->addTick(static_cast<double>(k + 1), QString::fromStdString(categories[k]));
    plot.xAxis->setTicker(ticker);
    plot.xAxis->setRange(0.4, static_cast<double>(categories.size()) + 0.6);
    plot.xAxis->setLabel("part / direction");
    plot.yAxis->setLabel(QString::fromStdString(quantity + " (" + testKind + "; box: quartiles, whiskers: 1.5 IQR)"));
    if (drawn > 0) {
        const double pad = hi > lo ? 0.1 * (hi - lo) : std::max(1e-9, 0.1 * std::abs(hi));
        plot.yAxis->setRange(lo - pad, hi + 2.5 * pad);  // room for the legend above the data
    }
    plot.legend->setVisible(drawn > 0);
    plot.axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    plot.replot();
    return drawn;
}

}  // namespace petiolab::app
