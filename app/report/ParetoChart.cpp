#include "app/report/ParetoChart.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <qcustomplot.h>

#include "app/report/FigureLayout.h"

namespace petiolab::app {

namespace {

QCPItemStraightLine* horizontal(QCustomPlot& plot, double y, const QColor& colour, Qt::PenStyle style,
                                const QString& label) {
    auto* line = new QCPItemStraightLine(&plot);
    line->point1->setCoords(0, y);
    line->point2->setCoords(1, y);
    line->setPen(QPen(colour, 1.6, style));
    auto* text = new QCPItemText(&plot);
    text->position->setType(QCPItemPosition::ptAxisRectRatio);
    text->position->setTypeY(QCPItemPosition::ptPlotCoords);
    // Left end: the legend sits top right and would hide a label there.
    text->position->setCoords(0.01, y);
    text->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
    text->setText(label);
    text->setColor(colour);
    return line;
}

// Factor names are long ParameterSet keys; the ticks show them shortened.
QString tickLabel(const std::string& name) {
    QString s = QString::fromStdString(name);
    s.replace("bond_", "").replace("_N_per_m3", "").replace("_Pa", "").replace('_', ' ');
    return s;
}

}  // namespace

ParetoItems drawParetoChart(QCustomPlot& plot, const nlohmann::json* lenth, const std::vector<std::string>& significant,
                            const std::string& title) {
    resetFigureLayout(plot, title);
    ParetoItems items;
    if (lenth == nullptr || !lenth->contains("effects")) {
        auto* text = new QCPItemText(&plot);
        text->position->setType(QCPItemPosition::ptAxisRectRatio);
        text->position->setCoords(0.5, 0.5);
        text->setText("No Lenth analysis in these results");
        plot.legend->setVisible(false);
        plot.replot();
        return items;
    }
    struct Effect {
        std::string name;
        double magnitude;
        bool me, sme, carried;
    };
    std::vector<Effect> effects;
    for (const auto& e : (*lenth)["effects"]) {
        const std::string name = e.value("name", "");
        effects.push_back({name, std::abs(e.value("effect", 0.0)), e.value("exceeds_me", false),
                           e.value("exceeds_sme", false),
                           std::find(significant.begin(), significant.end(), name) != significant.end()});
    }
    std::stable_sort(effects.begin(), effects.end(), [](const Effect& a, const Effect& b) { return a.magnitude > b.magnitude; });

    // Three colour classes: above SME, above ME, carried on by ANOVA p only, neither.
    struct Class {
        const char* label;
        QColor colour;
    };
    const Class classes[] = {{"> SME", QColor(180, 30, 30)},
                             {"> ME", QColor(230, 120, 20)},
                             {"significant by ANOVA p", QColor(70, 130, 200)},
                             {"not significant", QColor(170, 170, 170)}};
    auto classOf = [](const Effect& e) { return e.sme ? 0 : e.me ? 1 : e.carried ? 2 : 3; };
    QVector<double> keys[4], values[4];
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    double top = 0.0;
    for (std::size_t i = 0; i < effects.size(); ++i) {
        const int c = classOf(effects[i]);
        keys[c].push_back(static_cast<double>(i + 1));
        values[c].push_back(effects[i].magnitude);
        ticker->addTick(static_cast<double>(i + 1), tickLabel(effects[i].name));
        items.order.push_back(effects[i].name);
        items.magnitudes.push_back(effects[i].magnitude);
        top = std::max(top, effects[i].magnitude);
    }
    for (int c = 0; c < 4; ++c) {
        if (keys[c].isEmpty()) continue;
        auto* bars = new QCPBars(plot.xAxis, plot.yAxis);
        bars->setName(classes[c].label);
        bars->setBrush(classes[c].colour);
        bars->setPen(QPen(classes[c].colour.darker(140)));
        bars->setWidth(0.6);
        bars->setData(keys[c], values[c], true);
        items.bars.push_back(bars);
    }
    const double me = lenth->value("me", 0.0), sme = lenth->value("sme", 0.0);
    items.me = horizontal(plot, me, QColor(200, 0, 0), Qt::DashLine, QString("ME = %1").arg(me, 0, 'g', 4));
    items.sme = horizontal(plot, sme, QColor(90, 0, 120), Qt::DotLine, QString("SME = %1").arg(sme, 0, 'g', 4));
    plot.xAxis->setTicker(ticker);
    plot.xAxis->setTickLabelRotation(effects.size() > 4 ? 25 : 0);
    plot.xAxis->setRange(0.4, static_cast<double>(effects.size()) + 0.6);
    plot.xAxis->setLabel("factor (sorted by |effect|)");
    plot.yAxis->setLabel("|effect| (response units)");
    plot.yAxis->setRange(0, std::max({top, me, sme}) * 1.12 + 1e-300);
    plot.legend->setVisible(true);
    plot.replot();
    return items;
}

}  // namespace petiolab::app
