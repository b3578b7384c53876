#pragma once
// Verlet neighbour list built through a cell list: every pair (i < j) closer
// than Ri + Rj + skin, stored by i with j ascending (CSR), except the pairs the
// caller excludes (bonded pairs: their bond carries their contact). The world
// rebuilds it once any sphere or wall has moved more than skin/2 since the last
// build; the contact history of pairs present in both lists is carried over by a
// merge of the sorted rows. Built in parallel with a count-then-fill pass, so the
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
    std::vector<ContactHistory>& history() { return history_; }
    const std::vector<ContactHistory>& history() const { return history_; }
    std::size_t memoryBytes() const;

private:
    double skin_ = 0.0;
    int threads_ = 1;
    int parallelMin_ = 4096;
    int rebuilds_ = 0;
    std::vector<int> rowStart_, second_;
    std::vector<ContactHistory> history_;
    std::vector<Vec3> xAtBuild_;
    // scratch, kept to avoid reallocation
    std::vector<int> cellStart_, cellItems_, count_;
    std::vector<int> oldRowStart_, oldSecond_;
    std::vector<ContactHistory> oldHistory_;
};

}  // namespace petiolab::sim
