#include "sim/SlabColouring.h"

#include <algorithm>
#include <cmath>

namespace petiolab::sim {

void SlabColouring::build(const std::vector<Vec3>& x, double width) {
    const int n = static_cast<int>(x.size());
    label_.assign(static_cast<std::size_t>(n), 0);
    items_.resize(static_cast<std::size_t>(n));
    if (n == 0 || !(width > 0.0)) {
        start_.assign({0, n});
        for (int i = 0; i < n; ++i) items_[static_cast<std::size_t>(i)] = i;
        return;
    }
    Vec3 lo = x[0], hi = x[0];
    for (const Vec3& p : x) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    // The axis: the one the sphere order sweeps least often (a builder's lattice
    // loops run one axis slowest), so that a slab is nearly a contiguous range of
    // indices and its loop streams through memory; among the axes long enough for
    // six slabs (parallel work for two threads per colour), else the longest.
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    {
        Vec3 travel = Vec3::Zero();
        for (int i = 1; i < n; ++i) travel += (x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(i - 1)]).cwiseAbs();
        double best = 1e300;
        for (int a = 0; a < 3; ++a) {
            const double ext = hi[a] - lo[a];
            if (ext < 6.0 * width) continue;
            const double sweeps = travel[a] / ext;
            if (sweeps < best) {
                best = sweeps;
                axis = a;
            }
        }
    }
    // A stray sphere far away must not create millions of empty slabs.
    const double extent = hi[axis] - lo[axis];
    const double w = std::max(width, extent / (4.0 * n + 16.0));
    const int slabs = std::max(1, static_cast<int>(extent / w) + 1);
    start_.assign(static_cast<std::size_t>(slabs + 1), 0);
    for (int i = 0; i < n; ++i) {
        const int s = std::clamp(static_cast<int>((x[static_cast<std::size_t>(i)][axis] - lo[axis]) / w), 0, slabs - 1);
        label_[static_cast<std::size_t>(i)] = s;
        ++start_[static_cast<std::size_t>(s + 1)];
    }
    for (int s = 0; s < slabs; ++s) start_[static_cast<std::size_t>(s + 1)] += start_[static_cast<std::size_t>(s)];
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int i = 0; i < n; ++i) items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(label_[static_cast<std::size_t>(i)])]++)] = i;
}

}  // namespace petiolab::sim
