#pragma once
// How far the gap shrinks once an effect is added (issue 13 section 4),
// measured on cells held out of the refit that added it (EffectRefit.h), never
// on the cells it was fitted on.
//  - Each held-out cell has its standardised gap before (the calibrated model)
//    and after (the refitted model with the effect), both simulated.
//  - Overall, the gap is the sum of capped squares of the cells, min(z^2,
//    cap^2): a cell the model misses by a curve shape no parameter reaches
//    (the packing's start-up toe, thousands of standard errors off) counts
//    cap^2 before and after alike, so it can neither make every shrink look
//    like 0 nor let the noise of its own simulation decide one. (A Huber
//    loss, linear beyond the cap, left such a cell the largest term: a 1 %
//    change in it outweighed every cell within the scatter.)
//    The shrink is 1 - after / before: 1 when the gap closes, 0 when nothing
//    changes, negative when the effect makes it worse. The plain chi-squares
//    are reported beside it.
//  - The interval is a percentile bootstrap over the lab's specimens: each
//    replicate moves every cell's lab value by `labShift` (in standard errors,
//    from resampled specimens), which moves its gap before and after alike.
#include <vector>

#include <vector>

#include <Eigen/Dense>

namespace petiolab::fitting {

struct ShrinkOptions {
    double lossCap = 10.0;  // in standard errors
    double level = 0.95;  // of the bootstrap interval
};

struct ShrinkMeasure {
    double lossBefore = 0.0;
    double lossAfter = 0.0;
    double chiSquareBefore = 0.0;
    double chiSquareAfter = 0.0;
    double shrink = 0.0;
    double low = 0.0;     // bootstrap interval of the shrink
    double high = 0.0;
    int replicates = 0;   // bootstrap replicates used (0: no interval)
    int cells = 0;
    // The loss after, per bootstrap replicate in the replicates' order: paired
    // with another refit's measured on the same cells with the same replicates.
    std::vector<double> replicateLossAfter;
};

// An effect's refit against the control (the base parameters refitted alone)
// on the same held-out cells: the share of the gap the control leaves that
// the effect closes, 1 - L_effect / L_control, with its bootstrap interval
// over the same replicates, paired. Two refits that both shrink a large gap
// by most of it differ little in their shrinks; whether the effect predicts
// the held-out tests better than the base parameters alone shows here.
struct ControlComparison {
    double gain = 0.0;
    double low = 0.0;
    double high = 0.0;
    int replicates = 0;
    bool paired = false;  // false: no common replicates (no interval; the caller falls back)
};

ControlComparison compareWithControl(const ShrinkMeasure& effect, const ShrinkMeasure& control, double level = 0.95);

// The capped square of one standardised gap, min(z^2, cap^2) (see above).
double cappedLoss(double z, double cap);

// before, after: standardised gaps of the held-out cells; labShift:
// replicates x cells (may have no rows: no interval). Throws Error when the
// sizes disagree or there is no cell.
ShrinkMeasure measureShrink(const Eigen::VectorXd& before, const Eigen::VectorXd& after, const Eigen::MatrixXd& labShift,
                            const ShrinkOptions& options = {});

}  // namespace petiolab::fitting
