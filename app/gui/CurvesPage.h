#pragma once
// The Curves page: one test's curve with its linear window shaded and
// draggable (a drag is one undoable edit; the slope and modulus shown are
// those of the re-run study analysis), the tests table, the group table, the
// grouped bar chart with error bars and the ANOVA tables.
#include <string>

#include <QWidget>

#include "app/report/CurveFigure.h"

class QComboBox;
class QLabel;
class QListWidget;
class QMouseEvent;
class QTableWidget;
class QTabWidget;
class QCustomPlot;

namespace petiolab::app {

class StudyDocument;

class CurvesPage : public QWidget {
    Q_OBJECT
public:
    explicit CurvesPage(StudyDocument& doc, QWidget* parent = nullptr);

    void showTest(const std::string& testId);
    const std::string& currentTest() const { return current_; }
    // Pushes the undoable edit a completed drag makes ([from, to] display units).
    void commitWindow(double fromDisplay, double toDisplay);
    void resetWindow();  // back to the automatic window (undoable)

    QCustomPlot* curvePlot() const { return plot_; }
    QCustomPlot* groupPlot() const { return groupPlot_; }
    QComboBox* groupQuantityCombo() const { return quantity_; }
    QComboBox* groupChartStyleCombo() const { return chartStyle_; }
    QTableWidget* testsTable() const { return tests_; }
    QTableWidget* groupsTable() const { return groups_; }
    QTableWidget* anovaTable() const { return anova_; }
    QLabel* numbersLabel() const { return numbers_; }
    const CurveFigureItems& figureItems() const { return items_; }

signals:
    void importRequested();

private:
    void refresh();
    void redrawCurve();
    void redrawGroupChart();
    void onPress(QMouseEvent* e);
    void onMove(QMouseEvent* e);
    void onRelease(QMouseEvent* e);

    StudyDocument& doc_;
    std::string current_;
    QListWidget* list_;
    QCustomPlot* plot_;
    QCustomPlot* groupPlot_;
    QComboBox* quantity_;    // "G_MPa (torsion)": a quantity of one test kind
    QComboBox* chartStyle_;  // bars (mean ± SD) or boxes (quartiles, 1.5 IQR whiskers, points)
    QLabel* numbers_;
    QTableWidget* tests_;
    QTableWidget* groups_;
    QTableWidget* anova_;
    QTabWidget* tabs_;
    CurveFigureItems items_;

    enum class Drag { None, Left, Right, Body };
    Drag drag_ = Drag::None;
    double dragFrom_ = 0, dragTo_ = 0, dragAnchor_ = 0;
};

}  // namespace petiolab::app
