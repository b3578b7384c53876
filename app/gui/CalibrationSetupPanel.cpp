#include "app/gui/CalibrationSetupPanel.h"

#include <map>
#include <string>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/workflow/calibration/CalibrationTargets.h"
#include "core/CommaList.h"
#include "core/Error.h"
#include "core/TestKindTraits.h"
#include "fitting/calibration/CalibrationTarget.h"
#include "sim/DemSimulator.h"

namespace petiolab::app {

namespace {

constexpr const char* kPresets[] = {"study-calibrated", "study-screening-low", "study-screening-high", "breakable-demo"};
constexpr int kExplicit = 2;  // the ranges combo's "explicit factors" entry

QTableWidgetItem* checkItem(bool checked) {
    auto* i = new QTableWidgetItem;
    i->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
    i->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
    return i;
}

QTableWidgetItem* fixedItem(const std::string& text) {
    auto* i = new QTableWidgetItem(QString::fromStdString(text));
    i->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    return i;
}

// A number in an editable cell, SI; throws Error naming the cell when it is not one.
double cellNumber(const QTableWidget& t, int row, int column, const std::string& what) {
    bool ok = false;
    const double v = t.item(row, column) ? t.item(row, column)->text().toDouble(&ok) : 0.0;
    if (!ok) throw Error(what + ": '" + (t.item(row, column) ? t.item(row, column)->text().toStdString() : "") +
                         "' is not a number");
    return v;
}

}  // namespace

CalibrationSetupPanel::CalibrationSetupPanel(QWidget* parent)
    : QWidget(parent), targets_(new QTableWidget(0, 3)), holdout_(new QComboBox), ranges_(new QComboBox),
      factors_(new QTableWidget(0, 4)), base_(new QComboBox) {
    setObjectName("calibrationSetup");
    const CalibrationSetup defaults;
    targets_->setObjectName("calibrationTargets");
    targets_->setHorizontalHeaderLabels({tr("use"), tr("target"), tr("weight")});
    targets_->horizontalHeader()->setStretchLastSection(true);
    targets_->setToolTip(tr("The weight multiplies the inverse variance of the target's group mean "
                            "(petiolab calibrate --targets test.feature:weight)"));
    holdout_->setObjectName("calibrationHoldout");
    holdout_->setEditable(true);
    holdout_->setToolTip(tr("auto: leave one test kind out; none; test kinds or test.feature held out; or a "
                            "group part=..., moisture_group=..., direction=... (comma separated, as --holdout)"));
    holdout_->addItems({QString::fromStdString(defaults.holdout), "none"});
    ranges_->setObjectName("calibrationRanges");
    ranges_->addItems({tr("data: start and ranges from the study's moduli and strengths"),
                       tr("study: the paper's Table 3"), tr("explicit: the checked factors below")});
    factors_->setObjectName("calibrationFactors");
    factors_->setHorizontalHeaderLabels({tr("use"), tr("factor"), tr("low (SI)"), tr("high (SI)")});
    factors_->horizontalHeader()->setStretchLastSection(true);
    // Table 3's factors as the explicit list's start, named as the solver names them.
    for (const auto& f : fitting::studyBondFactors(sim::DemSimulator().parameterSpecs())) {
        const int r = factors_->rowCount();
        factors_->insertRow(r);
        factors_->setItem(r, 0, checkItem(true));
        factors_->setItem(r, 1, fixedItem(f.name));
        factors_->setItem(r, 2, new QTableWidgetItem(QString::number(f.low, 'g', 6)));
        factors_->setItem(r, 3, new QTableWidgetItem(QString::number(f.high, 'g', 6)));
    }
    base_->setObjectName("calibrationBase");
    for (const char* p : kPresets) base_->addItem(p);
    base_->setCurrentText(QString::fromStdString(defaults.base));

    auto* form = new QFormLayout;
    form->addRow(tr("Base parameters"), base_);
    form->addRow(tr("Held out (validation)"), holdout_);
    form->addRow(tr("Factors and ranges"), ranges_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(new QLabel(tr("Targets (the study's tests; uncheck to leave one out of the fit):")));
    layout->addWidget(targets_, 2);
    layout->addWidget(new QLabel(tr("Explicit factors:")));
    layout->addWidget(factors_, 1);
    connect(ranges_, &QComboBox::currentIndexChanged, this, &CalibrationSetupPanel::rangesChanged);
    rangesChanged();
}

void CalibrationSetupPanel::rangesChanged() { factors_->setEnabled(ranges_->currentIndex() == kExplicit); }

void CalibrationSetupPanel::offerStudy(const StudyAnalysisResult& analysis) {
    // A new analysis (an edited window, say) keeps what the user chose for
    // the targets it still offers.
    std::map<std::string, std::pair<bool, double>> chosen;
    for (int r = 0; r < targets_->rowCount(); ++r) {
        const auto* w = qobject_cast<const QDoubleSpinBox*>(targets_->cellWidget(r, 2));
        chosen[targets_->item(r, 1)->text().toStdString()] = {targets_->item(r, 0)->checkState() == Qt::Checked,
                                                               w ? w->value() : 1.0};
    }
    targets_->setRowCount(0);
    for (const std::string& spec : defaultTargetSpecs(analysis)) {
        const auto before = chosen.find(spec);
        const int r = targets_->rowCount();
        targets_->insertRow(r);
        targets_->setItem(r, 0, checkItem(before == chosen.end() || before->second.first));
        targets_->setItem(r, 1, fixedItem(spec));
        auto* w = new QDoubleSpinBox;
        w->setRange(0.01, 100.0);
        w->setDecimals(2);
        w->setValue(before == chosen.end() ? 1.0 : before->second.second);
        targets_->setCellWidget(r, 2, w);
    }
    // Held out: the CLI's choices, then each kind the study has.
    const QString current = holdout_->currentText();
    holdout_->clear();
    holdout_->addItems({QString::fromStdString(CalibrationSetup{}.holdout), "none"});
    for (TestKind k : allTestKinds())
        for (const auto& t : analysis.tests)
            if (t.kind == k) {
                holdout_->addItem(QString::fromUtf8(traitsOf(k).name));
                break;
            }
    holdout_->setCurrentText(current);
}

CalibrationSetup CalibrationSetupPanel::setup() const {
    CalibrationSetup s;
    // Targets: empty (the study's own defaults, exactly as the CLI without
    // --targets) while every offered target is checked at weight 1.
    std::vector<std::string> chosen;
    bool allDefault = true;
    for (int r = 0; r < targets_->rowCount(); ++r) {
        const bool use = targets_->item(r, 0)->checkState() == Qt::Checked;
        const auto* w = qobject_cast<const QDoubleSpinBox*>(targets_->cellWidget(r, 2));
        const double weight = w ? w->value() : 1.0;
        allDefault = allDefault && use && weight == 1.0;
        if (!use) continue;
        const std::string spec = targets_->item(r, 1)->text().toStdString();
        chosen.push_back(weight == 1.0 ? spec : spec + ":" + QString::number(weight, 'g', 6).toStdString());
    }
    if (targets_->rowCount() > 0 && chosen.empty()) throw Error("no calibration target is checked");
    if (!allDefault) s.targets = joinList(chosen);
    s.holdout = holdout_->currentText().trimmed().toStdString();
    if (ranges_->currentIndex() == 0) s.ranges = "data";
    else if (ranges_->currentIndex() == 1) s.ranges = "study";
    else {
        std::vector<std::string> factors;
        for (int r = 0; r < factors_->rowCount(); ++r) {
            if (factors_->item(r, 0)->checkState() != Qt::Checked) continue;
            const std::string name = factors_->item(r, 1)->text().toStdString();
            const double lo = cellNumber(*factors_, r, 2, name + " low"), hi = cellNumber(*factors_, r, 3, name + " high");
            factors.push_back(name + ":" + QString::number(lo, 'g', 17).toStdString() + ":" +
                              QString::number(hi, 'g', 17).toStdString());
        }
        if (factors.empty()) throw Error("explicit ranges: no factor is checked");
        s.ranges = joinList(factors);
    }
    s.base = base_->currentText().toStdString();
    return s;
}

}  // namespace petiolab::app
