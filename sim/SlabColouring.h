#pragma once
// Race-free, thread-count-independent parallel force scatter. Spheres are
// labelled by the slab (along the longest side of their bounding box) they lie
// in when the neighbour list is built; slabs are at least as wide as the longest
// interaction then, so a pair or bond owned by sphere i (its lower index) only
// touches spheres of i's slab and the two next to it. Slabs are processed in
// three colours (slab % 3): slabs of one colour write disjoint spheres and run in
// parallel, the colours one after another, each slab's items serially in index
// order. Every sphere thus receives its contributions in one fixed order, on any
// number of threads, and the force loops need no per-pair buffers (memory) and
// no second gather pass (time).
#include <vector>

#include "sim/Vec3.h"

namespace petiolab::sim {

class SlabColouring {
public:
    void build(const std::vector<Vec3>& x, double width);
    int slabCount() const { return static_cast<int>(start_.size()) - 1; }
    int slabOf(int i) const { return label_[static_cast<std::size_t>(i)]; }
    // Whether i and j are labelled at most one slab apart (else their item runs serially).
    bool adjacent(int i, int j) const {
        const int d = label_[static_cast<std::size_t>(i)] - label_[static_cast<std::size_t>(j)];
        return d >= -1 && d <= 1;
    }
    // Spheres of slab s, ascending: items()[start()[s]] .. items()[start()[s+1] - 1].
    const std::vector<int>& start() const { return start_; }
    const std::vector<int>& items() const { return items_; }
    std::size_t memoryBytes() const { return (label_.capacity() + start_.capacity() + items_.capacity()) * sizeof(int); }

private:
    std::vector<int> label_, start_, items_;
};

}  // namespace petiolab::sim
