#pragma once
// The least-squares slope of y on x over the points a predicate picks: the
// virtual test's quick slope of its curve, compression's Poisson's ratio.
#include <cstddef>
#include <optional>
#include <vector>

namespace petiolab::sim {

// Empty when fewer than two points are picked or their x are all equal.
template <class Pick>
std::optional<double> leastSquaresSlope(const std::vector<double>& x, const std::vector<double>& y, Pick pick) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
        if (!pick(i)) continue;
        n += 1;
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    const double d = n * sxx - sx * sx;
    if (!(n >= 2 && d > 0)) return std::nullopt;
    return (n * sxy - sx * sy) / d;
}

}  // namespace petiolab::sim
