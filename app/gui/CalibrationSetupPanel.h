#pragma once
// The Calibration page's Setup tab: `petiolab calibrate`'s options as fields,
// starting at the CLI's defaults (CalibrationSetup): the study's default
// targets, each with a check box and a weight (the CLI's
// <test>.<feature>:weight); the held-out tests (auto, none, a kind, a target
// or a group); the ranges (data, the study's Table 3, or explicit factors
// with their low and high, SI); and the base preset.
#include <vector>

#include <QWidget>

#include "app/workflow/StudyAnalysis.h"
#include "app/workflow/calibration/CalibrationSetup.h"

class QComboBox;
class QTableWidget;

namespace petiolab::app {

class CalibrationSetupPanel : public QWidget {
    Q_OBJECT
public:
    explicit CalibrationSetupPanel(QWidget* parent = nullptr);

    // Lists the study's default targets (checked, weight 1, unless the user
    // chose otherwise for a target already listed) and offers its test kinds
    // as held-out choices; the other fields keep their values.
    void offerStudy(const StudyAnalysisResult& analysis);
    // The fields as the CLI's options; the resolution preset is the page's.
    CalibrationSetup setup() const;

    QTableWidget* targetsEditor() const { return targets_; }  // use, target, weight
    QComboBox* holdoutCombo() const { return holdout_; }
    QComboBox* rangesCombo() const { return ranges_; }        // data, study, explicit
    QTableWidget* factorsEditor() const { return factors_; }  // use, factor, low, high (SI)
    QComboBox* baseCombo() const { return base_; }

private:
    void rangesChanged();

    QTableWidget* targets_;
    QComboBox* holdout_;
    QComboBox* ranges_;
    QTableWidget* factors_;
    QComboBox* base_;
};

}  // namespace petiolab::app
