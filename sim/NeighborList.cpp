#include "sim/NeighborList.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "sim/Parallel.h"

namespace petiolab::sim {

namespace {

struct Grid {
    Vec3 lo;
    double cell = 1.0;
    int nx = 1, ny = 1, nz = 1;
    int index(int ix, int iy, int iz) const { return (iz * ny + iy) * nx + ix; }
    void coords(const Vec3& x, int& ix, int& iy, int& iz) const {
        ix = std::clamp(static_cast<int>((x.x() - lo.x()) / cell), 0, nx - 1);
        iy = std::clamp(static_cast<int>((x.y() - lo.y()) / cell), 0, ny - 1);
        iz = std::clamp(static_cast<int>((x.z() - lo.z()) / cell), 0, nz - 1);
    }
};

}  // namespace

bool NeighborList::needsRebuild(const Particles& p) const {
    const int n = p.size();
    if (static_cast<int>(xAtBuild_.size()) != n) return true;
    const double limit2 = 0.25 * skin_ * skin_;
    int flag = 0;
    const bool parallelWorth = n >= parallelMin_;  // see DemWorld.cpp
PETIOLAB_OMP(omp parallel for schedule(static) reduction(max : flag) num_threads(threads_) if(parallelWorth))
    for (int i = 0; i < n; ++i)
        if ((p.x[static_cast<std::size_t>(i)] - xAtBuild_[static_cast<std::size_t>(i)]).squaredNorm() > limit2)
            flag = 1;
    return flag != 0;
}

void NeighborList::build(const Particles& p, const PairExclusions& excl) {
    const int n = p.size();
    ++rebuilds_;
    // Keep the old rows for the history transfer.
    oldRowStart_.swap(rowStart_);
    oldSecond_.swap(second_);
    oldShear_.swap(shear_);
    oldRolling_.swap(rolling_);
    const bool haveOld = static_cast<int>(oldRowStart_.size()) == n + 1;

    rowStart_.assign(static_cast<std::size_t>(n + 1), 0);
    if (n == 0) {
        second_.clear(); shear_.clear(); rolling_.clear(); xAtBuild_.clear();
        return;
    }
    Vec3 lo = p.x[0], hi = p.x[0];
    for (const auto& x : p.x) {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
    }
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(lo[k]) || !std::isfinite(hi[k]))
            throw Error("a particle position became non-finite: the time step is too large or a law diverged");
    Grid g;
    g.lo = lo;
    g.cell = 2.0 * p.maxRadius() + skin_;
    // Cap the number of cells so a stray sphere far away cannot blow up memory.
    const auto dims = [&](double cell) {
        return Eigen::Vector3i(std::max(1, static_cast<int>((hi.x() - lo.x()) / cell) + 1),
                               std::max(1, static_cast<int>((hi.y() - lo.y()) / cell) + 1),
                               std::max(1, static_cast<int>((hi.z() - lo.z()) / cell) + 1));
    };
    Eigen::Vector3i d = dims(g.cell);
    while (static_cast<double>(d.x()) * d.y() * d.z() > 8.0 * n + 64.0) {
        g.cell *= 1.5;
        d = dims(g.cell);
    }
    g.nx = d.x(); g.ny = d.y(); g.nz = d.z();
    const int cells = g.nx * g.ny * g.nz;
    cellStart_.assign(static_cast<std::size_t>(cells + 1), 0);
    auto cellOf = [&](int i) {
        int ix, iy, iz;
        g.coords(p.x[static_cast<std::size_t>(i)], ix, iy, iz);
        return g.index(ix, iy, iz);
    };
    for (int i = 0; i < n; ++i) ++cellStart_[static_cast<std::size_t>(cellOf(i) + 1)];
    for (int c = 0; c < cells; ++c) cellStart_[static_cast<std::size_t>(c + 1)] += cellStart_[static_cast<std::size_t>(c)];
    cellItems_.resize(static_cast<std::size_t>(n));
    {
        std::vector<int>& fill = count_;
        fill.assign(cellStart_.begin(), cellStart_.end() - 1);
        for (int i = 0; i < n; ++i) cellItems_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cellOf(i))]++)] = i;
    }

    const bool haveExcl = excl.rowStart && static_cast<int>(excl.rowStart->size()) == n + 1;
    auto excluded = [&](int i, int j) {
        if (!haveExcl) return false;
        // Runs are short (a dozen bonds per sphere) and sorted: a linear scan is fastest.
        for (int s = (*excl.rowStart)[static_cast<std::size_t>(i)]; s < (*excl.rowStart)[static_cast<std::size_t>(i + 1)]; ++s) {
            const int e = excl.partner(s);
            if (e == j) return true;
            if (e > j) return false;
        }
        return false;
    };
    // Visits every j > i within cutoff and not excluded, in no particular order.
    auto forNeighbours = [&](int i, auto&& visit) {
        const Vec3& xi = p.x[static_cast<std::size_t>(i)];
        const double ri = p.radius[static_cast<std::size_t>(i)];
        int ix, iy, iz;
        g.coords(xi, ix, iy, iz);
        for (int z = std::max(0, iz - 1); z <= std::min(g.nz - 1, iz + 1); ++z)
            for (int y = std::max(0, iy - 1); y <= std::min(g.ny - 1, iy + 1); ++y)
                for (int x = std::max(0, ix - 1); x <= std::min(g.nx - 1, ix + 1); ++x) {
                    const int c = g.index(x, y, z);
                    for (int s = cellStart_[static_cast<std::size_t>(c)]; s < cellStart_[static_cast<std::size_t>(c + 1)]; ++s) {
                        const int j = cellItems_[static_cast<std::size_t>(s)];
                        if (j <= i) continue;
                        const double cut = ri + p.radius[static_cast<std::size_t>(j)] + skin_;
                        if ((p.x[static_cast<std::size_t>(j)] - xi).squaredNorm() < cut * cut && !excluded(i, j)) visit(j);
                    }
                }
    };

    count_.assign(static_cast<std::size_t>(n), 0);
    const bool parallelWorth = n >= parallelMin_;  // see DemWorld.cpp
PETIOLAB_OMP(omp parallel for schedule(dynamic, 256) num_threads(threads_) if(parallelWorth))
    for (int i = 0; i < n; ++i) {
        int c = 0;
        forNeighbours(i, [&](int) { ++c; });
        count_[static_cast<std::size_t>(i)] = c;
    }
    for (int i = 0; i < n; ++i) rowStart_[static_cast<std::size_t>(i + 1)] = rowStart_[static_cast<std::size_t>(i)] + count_[static_cast<std::size_t>(i)];
    const int pairs = rowStart_[static_cast<std::size_t>(n)];
    second_.resize(static_cast<std::size_t>(pairs));
    shear_.assign(static_cast<std::size_t>(pairs), Vec3::Zero());
    rolling_.assign(keepRolling_ ? static_cast<std::size_t>(pairs) : 0, Vec3::Zero());
    const bool oldRolling = keepRolling_ && oldRolling_.size() == oldShear_.size();
PETIOLAB_OMP(omp parallel for schedule(dynamic, 256) num_threads(threads_) if(parallelWorth))
    for (int i = 0; i < n; ++i) {
        int k = rowStart_[static_cast<std::size_t>(i)];
        const int begin = k;
        forNeighbours(i, [&](int j) {
            second_[static_cast<std::size_t>(k++)] = j;
        });
        std::sort(second_.begin() + begin, second_.begin() + k);
        if (haveOld) {
            // Merge the sorted old and new rows to carry the contact history over.
            int a = oldRowStart_[static_cast<std::size_t>(i)];
            const int aEnd = oldRowStart_[static_cast<std::size_t>(i + 1)];
            for (int b = begin; b < k && a < aEnd;) {
                const int ja = oldSecond_[static_cast<std::size_t>(a)], jb = second_[static_cast<std::size_t>(b)];
                if (ja == jb) {
                    shear_[static_cast<std::size_t>(b)] = oldShear_[static_cast<std::size_t>(a)];
                    if (oldRolling) rolling_[static_cast<std::size_t>(b)] = oldRolling_[static_cast<std::size_t>(a)];
                    ++a;
                    ++b;
                }
                else if (ja < jb) ++a;
                else ++b;
            }
        }
    }

    xAtBuild_ = p.x;
}

std::size_t NeighborList::memoryBytes() const {
    const auto ints = [](const std::vector<int>& v) { return v.capacity() * sizeof(int); };
    const auto vecs = [](const std::vector<Vec3>& v) { return v.capacity() * sizeof(Vec3); };
    return ints(rowStart_) + ints(second_) + vecs(shear_) + vecs(rolling_) + vecs(xAtBuild_) + ints(cellStart_) +
           ints(cellItems_) + ints(count_) + ints(oldRowStart_) + ints(oldSecond_) + vecs(oldShear_) + vecs(oldRolling_);
}

}  // namespace petiolab::sim
