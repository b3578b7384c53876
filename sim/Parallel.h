#pragma once
// OpenMP pragmas that vanish (without an unknown-pragma warning) when the
// compiler has no OpenMP. Every parallel loop in sim/ writes only to what it
// owns: per-particle loops their particle, the force loops the spheres of their
// slab and its neighbours, slabs of one colour at a time (SlabColouring). No loop
// has a data race and every sum is formed in a fixed order: results do not
// depend on the thread count.
#ifdef _OPENMP
#include <omp.h>
#define PETIOLAB_OMP_STR(...) #__VA_ARGS__
#define PETIOLAB_OMP(...) _Pragma(PETIOLAB_OMP_STR(__VA_ARGS__))
#else
#define PETIOLAB_OMP(...)
#endif

namespace petiolab::sim {

inline int availableThreads() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

}  // namespace petiolab::sim
