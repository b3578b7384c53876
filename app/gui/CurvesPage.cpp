#include "app/gui/CurvesPage.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMouseEvent>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include "app/gui/StudyDocument.h"
#include "app/gui/TableFill.h"
#include "app/gui/UndoCommands.h"
#include "app/report/GroupBoxChart.h"
#include "app/report/GroupChart.h"
#include "app/report/ReportTable.h"

namespace petiolab::app {

namespace {
constexpr int kEdgePx = 7;  // how close to a window edge a press grabs the edge

ReportTable allAnovas(const StudyAnalysisResult& r) {
    ReportTable t;
    t.headers = {"quantity", "design", "source", "SS", "df", "MS", "F", "p"};
    for (const auto& a : r.anovas) {
        const ReportTable one = anovaTable(a);
        for (const auto& row : one.rows) {
            std::vector<std::string> full{a.quantity, a.design};
            full.insert(full.end(), row.begin(), row.end());
            t.rows.push_back(std::move(full));
        }
    }
    return t;
}
}  // namespace

CurvesPage::CurvesPage(StudyDocument& doc, QWidget* parent)
    : QWidget(parent),
      doc_(doc),
      list_(new QListWidget),
      plot_(new QCustomPlot),
      groupPlot_(new QCustomPlot),
      quantity_(new QComboBox),
      chartStyle_(new QComboBox),
      numbers_(new QLabel),
      tests_(new QTableWidget),
      groups_(new QTableWidget),
      anova_(new QTableWidget),
      tabs_(new QTabWidget) {
    setObjectName("CurvesPage");
    list_->setObjectName("testList");
    plot_->setObjectName("curvePlot");
    groupPlot_->setObjectName("groupPlot");
    numbers_->setObjectName("numbersLabel");
    tests_->setObjectName("testsTable");
    groups_->setObjectName("groupsTable");
    anova_->setObjectName("anovaTable");
    quantity_->setObjectName("groupQuantity");
    chartStyle_->setObjectName("groupChartStyle");
    chartStyle_->addItems({tr("bars (mean ± SD)"), tr("boxes (quartiles, 1.5 IQR whiskers, every test)")});
    numbers_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    numbers_->setWordWrap(true);
    plot_->setInteractions(QCP::iRangeZoom | QCP::iRangeDrag);
    plot_->setMinimumSize(400, 280);

    auto* importButton = new QPushButton(tr("Import curve…"));
    auto* resetButton = new QPushButton(tr("Automatic window"));
    resetButton->setObjectName("resetWindow");
    resetButton->setToolTip(tr("Drop the hand-set window of this test (undoable)"));
    connect(importButton, &QPushButton::clicked, this, &CurvesPage::importRequested);
    connect(resetButton, &QPushButton::clicked, this, &CurvesPage::resetWindow);

    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(list_);
    leftLayout->addWidget(importButton);

    auto* plotBox = new QWidget;
    auto* plotLayout = new QVBoxLayout(plotBox);
    plotLayout->setContentsMargins(0, 0, 0, 0);
    plotLayout->addWidget(plot_, 1);
    auto* row = new QHBoxLayout;
    row->addWidget(numbers_, 1);
    row->addWidget(resetButton);
    plotLayout->addLayout(row);

    auto* chart = new QWidget;
    auto* chartLayout = new QVBoxLayout(chart);
    auto* chartBar = new QHBoxLayout;
    chartBar->addWidget(quantity_, 1);
    chartBar->addWidget(chartStyle_);
    chartLayout->addLayout(chartBar);
    chartLayout->addWidget(groupPlot_, 1);
    tabs_->addTab(tests_, tr("Tests"));
    tabs_->addTab(groups_, tr("Groups"));
    tabs_->addTab(chart, tr("Group chart"));
    tabs_->addTab(anova_, tr("ANOVA"));

    auto* top = new QSplitter(Qt::Horizontal);
    top->addWidget(left);
    top->addWidget(plotBox);
    top->setStretchFactor(1, 1);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(top);
    split->addWidget(tabs_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(split);

    connect(list_, &QListWidget::currentTextChanged, this, [this](const QString& id) {
        if (!id.isEmpty() && id.toStdString() != current_) showTest(id.toStdString());
    });
    connect(quantity_, &QComboBox::currentTextChanged, this, [this] { redrawGroupChart(); });
    connect(chartStyle_, &QComboBox::currentIndexChanged, this, [this] { redrawGroupChart(); });
    connect(plot_, &QCustomPlot::mousePress, this, &CurvesPage::onPress);
    connect(plot_, &QCustomPlot::mouseMove, this, &CurvesPage::onMove);
    connect(plot_, &QCustomPlot::mouseRelease, this, &CurvesPage::onRelease);
    connect(&doc_, &StudyDocument::studyOpened, this, &CurvesPage::refresh);
    connect(&doc_, &StudyDocument::studyChanged, this, &CurvesPage::refresh);
    connect(&doc_, &StudyDocument::analysisChanged, this, &CurvesPage::refresh);
}

void CurvesPage::refresh() {
    const QString keep = QString::fromStdString(current_);
    list_->blockSignals(true);
    list_->clear();
    for (const auto& t : doc_.study().tests) list_->addItem(QString::fromStdString(t.id));
    list_->blockSignals(false);
    if (doc_.test(current_) == nullptr) current_ = doc_.study().tests.empty() ? std::string() : doc_.study().tests.front().id;
    const auto found = list_->findItems(QString::fromStdString(current_), Qt::MatchExactly);
    if (!found.isEmpty()) {
        list_->blockSignals(true);
        list_->setCurrentItem(found.front());
        list_->blockSignals(false);
    }
    const auto analysis = doc_.analysis();
    if (analysis) {
        fillTable(*tests_, app::testsTable(*analysis));
        fillTable(*groups_, app::groupsTable(*analysis));
        fillTable(*anova_, allAnovas(*analysis));
        const QString q = quantity_->currentText();
        quantity_->blockSignals(true);
        quantity_->clear();
        // One entry per quantity and test kind: peak_force_N is both tension's and bending's.
        std::vector<std::string> entries;
        for (const auto& g : analysis->groups) {
            const std::string e = g.quantity + " (" + g.testKind + ")";
            if (std::find(entries.begin(), entries.end(), e) == entries.end()) entries.push_back(e);
        }
        for (const auto& e : entries) quantity_->addItem(QString::fromStdString(e));
        const int i = quantity_->findText(q.isEmpty() ? "G_MPa (torsion)" : q);
        quantity_->setCurrentIndex(std::max(0, i));
        quantity_->blockSignals(false);
    } else {
        tests_->clear();
        groups_->clear();
        anova_->clear();
        tests_->setRowCount(0);
        groups_->setRowCount(0);
        anova_->setRowCount(0);
    }
    redrawCurve();
    redrawGroupChart();
}

void CurvesPage::showTest(const std::string& testId) {
    current_ = testId;
    const auto found = list_->findItems(QString::fromStdString(testId), Qt::MatchExactly);
    if (!found.isEmpty()) {
        list_->blockSignals(true);
        list_->setCurrentItem(found.front());
        list_->blockSignals(false);
    }
    redrawCurve();
}

void CurvesPage::redrawCurve() {
    items_ = {};
    const TestRecord* test = doc_.test(current_);
    if (test == nullptr) {
        plot_->clearGraphs();
        plot_->clearItems();
        plot_->replot();
        numbers_->setText(doc_.isOpen() ? tr("No test in this study: import a curve.") : tr("No study open."));
        return;
    }
    const TestAnalysis* a = doc_.testAnalysis(current_);
    TestNumbers n;
    if (a != nullptr) {
        n = testNumbers(*a);
    } else {
        n.testId = test->id;
        n.kind = test->kind;
    }
    items_ = drawCurveFigure(*plot_, test->curve, n);
    const DisplayUnits u = displayUnits(n.kind);
    QString text;
    if (a == nullptr) {
        text = doc_.analysisPending() ? tr("analysing…") : tr("not analysed");
    } else if (!n.error.empty()) {
        text = tr("not analysed: %1").arg(QString::fromStdString(n.error));
    } else {
        auto f = [](const std::optional<double>& v, int d = 4) {
            return QString::fromStdString(v ? formatNumber(*v, d) : std::string("–"));
        };
        text = tr("slope %1 ± %2 %3 (R² %4), window %5–%6 %7%8; peak %9 %10")
                   .arg(f(n.slope), f(n.slopeSe, 2), QString::fromStdString(u.slopeUnit), f(n.r2, 5), f(n.windowFrom, 4),
                        f(n.windowTo, 4), QString::fromStdString(u.xUnit),
                        n.windowAutomatic ? tr(" (automatic)") : tr(" (set by hand)"), f(n.peak),
                        QString::fromStdString(u.peakUnit));
        if (n.G_MPa)
            text += tr("; G = %1 MPa with K = %2 mm⁴ (%3)")
                        .arg(f(n.G_MPa), f(n.K_mm4), QString::fromStdString(n.kSource));
        if (doc_.analysisPending()) text += tr("  [re-analysing…]");
    }
    numbers_->setText(text);
}

void CurvesPage::redrawGroupChart() {
    const auto analysis = doc_.analysis();
    if (!analysis) {
        groupPlot_->clearPlottables();
        groupPlot_->replot();
        return;
    }
    // "quantity (kind)" as the combo lists it.
    const std::string entry = quantity_->currentText().toStdString();
    const auto open = entry.rfind(" (");
    const std::string quantity = open == std::string::npos ? entry : entry.substr(0, open);
    const std::string kind = open == std::string::npos ? "" : entry.substr(open + 2, entry.size() - open - 3);
    if (chartStyle_->currentIndex() == 1) drawGroupBoxChart(*groupPlot_, *analysis, quantity, kind);
    else drawGroupChart(*groupPlot_, analysis->groups, quantity, kind);
}

void CurvesPage::commitWindow(double fromDisplay, double toDisplay) {
    const TestRecord* test = doc_.test(current_);
    if (test == nullptr) return;
    const double k = displayUnits(test->kind).xFactor;
    const double a = std::min(fromDisplay, toDisplay) / k, b = std::max(fromDisplay, toDisplay) / k;
    SetWindowCommand::Window before;
    if (const auto it = doc_.windowOverrides().find(current_); it != doc_.windowOverrides().end()) before = it->second;
    doc_.undoStack().push(new SetWindowCommand(doc_, current_, before, std::make_pair(a, b)));
}

void CurvesPage::resetWindow() {
    const auto it = doc_.windowOverrides().find(current_);
    if (it == doc_.windowOverrides().end()) return;
    doc_.undoStack().push(new SetWindowCommand(doc_, current_, it->second, std::nullopt));
}

void CurvesPage::onPress(QMouseEvent* e) {
    if (items_.window == nullptr || e->button() != Qt::LeftButton) return;
    const double from = items_.window->topLeft->coords().x(), to = items_.window->bottomRight->coords().x();
    const double px = e->position().x();
    const double pFrom = plot_->xAxis->coordToPixel(from), pTo = plot_->xAxis->coordToPixel(to);
    if (std::abs(px - pFrom) <= kEdgePx) drag_ = Drag::Left;
    else if (std::abs(px - pTo) <= kEdgePx) drag_ = Drag::Right;
    else if (px > pFrom && px < pTo) drag_ = Drag::Body;
    else return;
    dragFrom_ = from;
    dragTo_ = to;
    dragAnchor_ = plot_->xAxis->pixelToCoord(px);
    plot_->setInteraction(QCP::iRangeDrag, false);  // the press moves the window, not the view
}

void CurvesPage::onMove(QMouseEvent* e) {
    if (drag_ == Drag::None) {
        if (items_.window == nullptr) return;
        const double px = e->position().x();
        const double pFrom = plot_->xAxis->coordToPixel(items_.window->topLeft->coords().x());
        const double pTo = plot_->xAxis->coordToPixel(items_.window->bottomRight->coords().x());
        const bool edge = std::abs(px - pFrom) <= kEdgePx || std::abs(px - pTo) <= kEdgePx;
        plot_->setCursor(edge ? Qt::SizeHorCursor : (px > pFrom && px < pTo ? Qt::OpenHandCursor : Qt::ArrowCursor));
        return;
    }
    if (items_.window == nullptr) {  // redrawn under the drag by a finished analysis
        drag_ = Drag::None;
        return;
    }
    const double x = plot_->xAxis->pixelToCoord(e->position().x());
    double from = dragFrom_, to = dragTo_;
    if (drag_ == Drag::Left) from = std::max(0.0, x);
    else if (drag_ == Drag::Right) to = x;
    else {
        from += x - dragAnchor_;
        to += x - dragAnchor_;
    }
    setWindowSpan(items_, from, to);
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

void CurvesPage::onRelease(QMouseEvent*) {
    if (drag_ == Drag::None) return;
    drag_ = Drag::None;
    plot_->setInteraction(QCP::iRangeDrag, true);
    if (items_.window == nullptr) return;
    const double from = items_.window->topLeft->coords().x(), to = items_.window->bottomRight->coords().x();
    if (std::abs(from - dragFrom_) < 1e-12 && std::abs(to - dragTo_) < 1e-12) return;  // a click, not a drag
    commitWindow(from, to);
}

}  // namespace petiolab::app
