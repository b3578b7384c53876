#include "fitting/diagnosis/EffectRefit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.h"
#include "core/SignificantDigits.h"

namespace petiolab::fitting {

namespace {

// Minimum-norm least squares: directions the rows do not determine stay 0.
Eigen::VectorXd leastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
    if (a.cols() == 0) return Eigen::VectorXd(0);
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(a);
    cod.setThreshold(1e-9);
    return cod.solve(b);
}

}  // namespace

EffectRefitStep refitWithEffect(const Eigen::VectorXd& z, const Eigen::MatrixXd& base, const Eigen::VectorXd& effect,
                                const std::vector<int>& fitted, double reach, const EffectRefitOptions& o,
                                const std::vector<std::string>& baseNames) {
    return refitWithEffects(z, base, Eigen::MatrixXd(effect), fitted, {reach}, o, baseNames);
}

EffectRefitStep refitWithEffects(const Eigen::VectorXd& z, const Eigen::MatrixXd& base, const Eigen::MatrixXd& effects,
                                 const std::vector<int>& fitted, const std::vector<double>& reach,
                                 const EffectRefitOptions& o, const std::vector<std::string>& baseNames) {
    const Eigen::Index n = z.size(), nb = base.cols(), ne = effects.cols();
    if (base.rows() != n || effects.rows() != n) throw Error("effect refit: the sensitivities do not have one row per cell");
    if (static_cast<Eigen::Index>(reach.size()) != ne) throw Error("effect refit: one reach per effect column is needed");
    if (fitted.empty()) throw Error("effect refit: no cell left to fit once the held-out cells are set aside");
    for (int i : fitted)
        if (i < 0 || i >= n) throw Error("effect refit: a fitted row lies outside the cells");
    const Eigen::Index m = static_cast<Eigen::Index>(fitted.size());
    // The weighted rows: minimise |a x + y|^2 with x = (delta, magnitudes).
    Eigen::MatrixXd a(m, nb + ne);
    Eigen::VectorXd y(m);
    for (Eigen::Index r = 0; r < m; ++r) {
        const int i = fitted[static_cast<std::size_t>(r)];
        const double w = o.huberCap > 0 && std::abs(z(i)) > o.huberCap ? o.huberCap / std::abs(z(i)) : 1.0;
        // Only non-empty blocks: a row of a matrix without columns offsets
        // its null data pointer (undefined behaviour, UBSan's pointer-overflow).
        if (nb > 0) a.block(r, 0, 1, nb) = w * base.row(i);
        if (ne > 0) a.block(r, nb, 1, ne) = w * effects.row(i);
        y(r) = w * z(i);
    }
    EffectRefitStep out;
    out.fittedCells = static_cast<int>(m);
    // Effects held at a bound, and their values; the rest solved freely.
    std::vector<bool> held(static_cast<std::size_t>(ne), false);
    Eigen::VectorXd mags = Eigen::VectorXd::Zero(ne);
    Eigen::VectorXd delta;
    for (Eigen::Index round = 0; round <= ne; ++round) {
        std::vector<Eigen::Index> freeCols;
        for (Eigen::Index k = 0; k < nb; ++k) freeCols.push_back(k);
        Eigen::VectorXd rhs = -y;
        for (Eigen::Index j = 0; j < ne; ++j) {
            if (held[static_cast<std::size_t>(j)]) rhs -= mags(j) * a.col(nb + j);
            else freeCols.push_back(nb + j);
        }
        Eigen::MatrixXd af(m, static_cast<Eigen::Index>(freeCols.size()));
        for (std::size_t c = 0; c < freeCols.size(); ++c) af.col(static_cast<Eigen::Index>(c)) = a.col(freeCols[c]);
        const Eigen::VectorXd x = leastSquares(af, rhs);
        delta = x.head(nb);
        bool inside = true;
        for (std::size_t c = static_cast<std::size_t>(nb); c < freeCols.size(); ++c) {
            const Eigen::Index j = freeCols[c] - nb;
            const double v = x(static_cast<Eigen::Index>(c));
            const double cap = std::isfinite(reach[static_cast<std::size_t>(j)]) && reach[static_cast<std::size_t>(j)] > 0
                                   ? reach[static_cast<std::size_t>(j)]
                                   : std::numeric_limits<double>::infinity();
            mags(j) = v;
            if (!(v >= 0.0) || v > cap) {
                const double clipped = v > cap ? cap : 0.0;
                out.notes.push_back("the fitted magnitude " + significantDigits(v) + " x typical lies outside [0, " +
                                    significantDigits(cap) + "]; held at " + significantDigits(clipped));
                mags(j) = clipped;
                held[static_cast<std::size_t>(j)] = true;
                out.magnitudeClipped = true;
                inside = false;
            }
        }
        if (inside) break;
    }
    out.magnitudes = mags;
    out.magnitude = ne > 0 ? mags(0) : 0.0;
    out.baseLogStep = delta;
    for (Eigen::Index k = 0; k < nb; ++k)
        if (std::abs(out.baseLogStep(k)) > o.maxLogStep) {
            const std::string name = static_cast<std::size_t>(k) < baseNames.size() ? baseNames[static_cast<std::size_t>(k)]
                                                                                     : "base parameter " + std::to_string(k);
            out.notes.push_back(name + ": a step of " + significantDigits(std::exp(out.baseLogStep(k))) + " x capped at " +
                                significantDigits(std::exp(std::copysign(o.maxLogStep, out.baseLogStep(k)))) + " x");
            out.baseLogStep(k) = std::copysign(o.maxLogStep, out.baseLogStep(k));
        }
    return out;
}

}  // namespace petiolab::fitting
