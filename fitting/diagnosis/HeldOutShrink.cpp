#include "fitting/diagnosis/HeldOutShrink.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"

namespace petiolab::fitting {

namespace {

double totalLoss(const Eigen::VectorXd& z, double cap) {
    double s = 0.0;
    for (Eigen::Index i = 0; i < z.size(); ++i) s += cappedLoss(z(i), cap);
    return s;
}

double shrinkOf(double before, double after) { return before > 0 ? 1.0 - after / before : 0.0; }

// The p-quantile of sorted values, interpolated between order statistics.
double quantile(const std::vector<double>& sorted, double p) {
    const double h = p * static_cast<double>(sorted.size() - 1);
    const auto i = static_cast<std::size_t>(std::floor(h));
    const std::size_t j = std::min(i + 1, sorted.size() - 1);
    return sorted[i] + (h - static_cast<double>(i)) * (sorted[j] - sorted[i]);
}

}  // namespace

double cappedLoss(double z, double cap) {
    if (!(cap > 0)) return z * z;
    return std::min(z * z, cap * cap);
}

ShrinkMeasure measureShrink(const Eigen::VectorXd& before, const Eigen::VectorXd& after, const Eigen::MatrixXd& labShift,
                            const ShrinkOptions& o) {
    if (before.size() == 0) throw Error("shrink: no held-out cell");
    if (after.size() != before.size() || (labShift.rows() > 0 && labShift.cols() != before.size()))
        throw Error("shrink: the gaps before and after and the bootstrap shifts do not have one value per cell");
    if (!(o.level > 0 && o.level < 1)) throw Error("shrink: the interval's level must lie in (0, 1)");
    ShrinkMeasure m;
    m.cells = static_cast<int>(before.size());
    m.lossBefore = totalLoss(before, o.lossCap);
    m.lossAfter = totalLoss(after, o.lossCap);
    m.chiSquareBefore = before.squaredNorm();
    m.chiSquareAfter = after.squaredNorm();
    m.shrink = shrinkOf(m.lossBefore, m.lossAfter);
    m.low = m.high = m.shrink;
    if (labShift.rows() == 0) return m;
    std::vector<double> replicate;
    for (Eigen::Index b = 0; b < labShift.rows(); ++b) {
        // A lab value up by d standard errors takes d off the gap model - lab.
        const Eigen::VectorXd shift = labShift.row(b).transpose();
        const double after_b = totalLoss(after - shift, o.lossCap);
        m.replicateLossAfter.push_back(after_b);
        replicate.push_back(shrinkOf(totalLoss(before - shift, o.lossCap), after_b));
    }
    std::sort(replicate.begin(), replicate.end());
    m.replicates = static_cast<int>(replicate.size());
    m.low = quantile(replicate, 0.5 * (1.0 - o.level));
    m.high = quantile(replicate, 0.5 * (1.0 + o.level));
    return m;
}

ControlComparison compareWithControl(const ShrinkMeasure& effect, const ShrinkMeasure& control, double level) {
    if (!(level > 0 && level < 1)) throw Error("shrink: the interval's level must lie in (0, 1)");
    ControlComparison c;
    c.gain = shrinkOf(control.lossAfter, effect.lossAfter);
    c.low = c.high = c.gain;
    const std::size_t n = effect.replicateLossAfter.size();
    if (n == 0 || n != control.replicateLossAfter.size() || effect.cells != control.cells) return c;
    std::vector<double> replicate;
    for (std::size_t b = 0; b < n; ++b)
        replicate.push_back(shrinkOf(control.replicateLossAfter[b], effect.replicateLossAfter[b]));
    std::sort(replicate.begin(), replicate.end());
    c.paired = true;
    c.replicates = static_cast<int>(n);
    c.low = quantile(replicate, 0.5 * (1.0 - level));
    c.high = quantile(replicate, 0.5 * (1.0 + level));
    return c;
}

}  // namespace petiolab::fitting
