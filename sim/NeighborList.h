#pragma once
// Verlet neighbour list built through a cell list: every pair (i < j) closer
// than Ri + Rj + skin, stored by i with j ascending (CSR), except the pairs the
// caller excludes (bonded pairs: their bond carries their contact). The world
// rebuilds it once any sphere or wall has moved more than skin/2 since the last
// build; the contact history of pairs present in both lists is carried over by a
// merge of the sorted rows. The history is two arrays, the tangential springs and
// the rolling springs, the second only for a rolling law that keeps one (the
// pair loop then streams 24 bytes of history per pair, not 48). Built in parallel with a count-then-fill pass, so the
// result does not depend on the thread count.
#include <functional>
#include <vector>

#include "sim/ContactLaw.h"
#include "sim/Particles.h"

namespace petiolab::sim {

// Pairs left out of the list: for each i, a sorted run of partners j
// (rowStart has n + 1 entries; partner(s) is the j of slot s).
struct PairExclusions {
    const std::vector<int>* rowStart = nullptr;
    std::function<int(int slot)> partner;
};

class NeighborList {
public:
    void setSkin(double skin) { skin_ = skin; }
    void setThreads(int threads) { threads_ = threads < 1 ? 1 : threads; }
    void setParallelThreshold(int items) { parallelMin_ = items; }
    // Whether pairs keep a rolling spring (ContactHistory::rolling); takes effect at the next build.
    void setKeepsRolling(bool keep) { keepRolling_ = keep; }
    double skin() const { return skin_; }

    void build(const Particles& p, const PairExclusions& exclusions = {});
    // Whether any sphere has moved more than skin/2 since the last build.
    bool needsRebuild(const Particles& p) const;
    const std::vector<Vec3>& positionsAtBuild() const { return xAtBuild_; }

    int pairCount() const { return static_cast<int>(second_.size()); }
    int rebuilds() const { return rebuilds_; }
    // Pairs of sphere i are rowStart[i] .. rowStart[i+1]-1, partner second[k] > i.
    const std::vector<int>& rowStart() const { return rowStart_; }
    const std::vector<int>& secondOf() const { return second_; }
    // The history of pair k: shear()[k] and, when kept, rolling()[k] (else zero).
    std::vector<Vec3>& shear() { return shear_; }
    const std::vector<Vec3>& shear() const { return shear_; }
    std::vector<Vec3>& rolling() { return rolling_; }  // empty unless setKeepsRolling(true)
    const std::vector<Vec3>& rolling() const { return rolling_; }
    ContactHistory history(int k) const {
        const auto s = static_cast<std::size_t>(k);
        return ContactHistory{shear_[s], rolling_.empty() ? Vec3::Zero() : rolling_[s]};
    }
    void setHistory(int k, const ContactHistory& h) {
        const auto s = static_cast<std::size_t>(k);
        shear_[s] = h.shear;
        if (!rolling_.empty()) rolling_[s] = h.rolling;
    }
    std::size_t memoryBytes() const;

private:
    double skin_ = 0.0;
    int threads_ = 1;
    int parallelMin_ = 4096;
    int rebuilds_ = 0;
    bool keepRolling_ = false;
    std::vector<int> rowStart_, second_;
    std::vector<Vec3> shear_, rolling_;
    std::vector<Vec3> xAtBuild_;
    // scratch, kept to avoid reallocation
    std::vector<int> cellStart_, cellItems_, count_;
    std::vector<int> oldRowStart_, oldSecond_;
    std::vector<Vec3> oldShear_, oldRolling_;
};

}  // namespace petiolab::sim
