#include "app/report/FigureLayout.h"

#include <qcustomplot.h>

namespace petiolab::app {

QCPAxisRect* resetFigureLayout(QCustomPlot& plot, const std::string& title) {
    plot.clearPlottables();
    plot.clearItems();
    plot.plotLayout()->clear();  // deletes the old axis rect, its axes and legend
    plot.plotLayout()->addElement(
        0, 0, new QCPTextElement(&plot, QString::fromStdString(title), QFont("sans", 10, QFont::Bold)));
    auto* rect = new QCPAxisRect(&plot);
    plot.plotLayout()->addElement(1, 0, rect);
    plot.xAxis = rect->axis(QCPAxis::atBottom);
    plot.yAxis = rect->axis(QCPAxis::atLeft);
    plot.xAxis2 = rect->axis(QCPAxis::atTop);
    plot.yAxis2 = rect->axis(QCPAxis::atRight);
    plot.legend = new QCPLegend;
    rect->insetLayout()->addElement(plot.legend, Qt::AlignTop | Qt::AlignRight);
    plot.legend->setLayer("legend");
    plot.legend->setFont(QFont("sans", 8));
    plot.legend->setVisible(false);
    return rect;
}

void finishCurvePlot(QCustomPlot& plot, const std::string& xLabel, const std::string& yLabel) {
    plot.xAxis->setLabel(QString::fromStdString(xLabel));
    plot.yAxis->setLabel(QString::fromStdString(yLabel));
    plot.rescaleAxes();
    plot.yAxis->setRangeLower(0);
    plot.xAxis->setRangeLower(0);
    plot.legend->setVisible(true);
    plot.replot();
}

}  // namespace petiolab::app
