#include "app/report/GroupChart.h"

#include <algorithm>
#include <map>

#include <qcustomplot.h>

namespace petiolab::app {

namespace {

// Lab order of the study's factor levels; anything else sorts after, by name.
int levelRank(const std::string& s) {
    static const std::vector<std::string> order{"tip", "middle", "end", "I", "II", "III", "left", "right"};
    const auto it = std::find(order.begin(), order.end(), s);
    return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

void addLevel(std::vector<std::string>& levels, const std::string& s) {
    if (std::find(levels.begin(), levels.end(), s) == levels.end()) levels.push_back(s);
}

void sortLevels(std::vector<std::string>& levels) {
    std::stable_sort(levels.begin(), levels.end(), [](const std::string& a, const std::string& b) {
        const int ra = levelRank(a), rb = levelRank(b);
        return ra != rb ? ra < rb : a < b;
    });
}

}  // namespace

std::vector<std::string> groupQuantities(const std::vector<GroupRow>& groups) {
    std::vector<std::string> q;
    for (const auto& g : groups) addLevel(q, g.quantity);
    return q;
}

int drawGroupChart(QCustomPlot& plot, const std::vector<GroupRow>& groups, const std::string& quantity,
                   const std::string& testKind) {
    plot.clearPlottables();
    plot.clearItems();
    std::vector<std::string> categories, moistures;
    std::map<std::pair<std::string, std::string>, const GroupRow*> cell;  // (category, moisture)
    for (const auto& g : groups) {
        if (g.quantity != quantity || (!testKind.empty() && g.testKind != testKind)) continue;
        const std::string category = g.part + (g.direction.empty() ? "" : " / " + g.direction);
        addLevel(categories, category);
        addLevel(moistures, g.moistureGroup);
        cell[{category, g.moistureGroup}] = &g;
    }
    std::stable_sort(categories.begin(), categories.end(), [](const std::string& a, const std::string& b) {
        // "tip / left" sorts by part first, then direction.
        const auto pa = a.substr(0, a.find(" / ")), pb = b.substr(0, b.find(" / "));
        if (levelRank(pa) != levelRank(pb)) return levelRank(pa) < levelRank(pb);
        return a < b;
    });
    sortLevels(moistures);

    static const QColor palette[] = {QColor(230, 159, 0), QColor(86, 180, 233), QColor(0, 158, 115),
                                     QColor(204, 121, 167), QColor(213, 94, 0), QColor(0, 114, 178)};
    auto* barsGroup = new QCPBarsGroup(&plot);
    const double width = 0.8 / std::max<std::size_t>(1, moistures.size());
    int drawn = 0;
    double top = 0;
    for (std::size_t m = 0; m < moistures.size(); ++m) {
        auto* bars = new QCPBars(plot.xAxis, plot.yAxis);
        bars->setName(QString::fromStdString("moisture " + moistures[m]));
        bars->setWidth(width);
        bars->setBarsGroup(barsGroup);
        const QColor c = palette[m % 6];
        bars->setBrush(c);
        bars->setPen(QPen(c.darker(140)));
        auto* errors = new QCPErrorBars(plot.xAxis, plot.yAxis);
        errors->removeFromLegend();
        errors->setDataPlottable(bars);
        QVector<double> keys, values, sds;
        for (std::size_t k = 0; k < categories.size(); ++k) {
            const auto it = cell.find({categories[k], moistures[m]});
            if (it == cell.end()) continue;
            keys.push_back(static_cast<double>(k + 1));
            values.push_back(it->second->mean);
            sds.push_back(it->second->n > 1 ? it->second->sd : 0.0);
            top = std::max(top, it->second->mean + it->second->sd);
            ++drawn;
        }
        bars->setData(keys, values, true);
        errors->setData(sds);
    }
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    for (std::size_t k = 0; k < categories.size(); ++k)
        ticker->addTick(static_cast<double>(k + 1), QString::fromStdString(categories[k]));
    plot.xAxis->setTicker(ticker);
    plot.xAxis->setRange(0.4, static_cast<double>(categories.size()) + 0.6);
    plot.xAxis->setLabel("part / direction");
    plot.yAxis->setLabel(QString::fromStdString(quantity + (testKind.empty() ? "" : " (" + testKind + ")") + " (mean ± SD)"));
    plot.yAxis->setRange(0, top > 0 ? top * 1.15 : 1.0);
    plot.legend->setVisible(drawn > 0);
    plot.axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    plot.replot();
    return drawn;
}

}  // namespace petiolab::app
