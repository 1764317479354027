#pragma once
// Splits the work of a step among threads so that they finish it together.
// Each thread takes a contiguous range of owners (particles are sorted by
// cell, so a range is a slab of the box) holding a share of the listed
// pairs, and kicks the same particles. The two CPUs of a shared virtual
// machine do not run equally fast (one was measured up to 30 % slower for
// minutes), so the shares follow the threads' measured speeds in the pair
// loop. Forces are summed in fixed point (fixedPoint.hpp): no split changes
// any result.
#include "neighbourList.hpp"

#include <cstdint>
#include <vector>

namespace dem {

// A thread's owners [begin, end).
using OwnerRange = IndexInterval;

// One thread's pair loop in the last step, on its own cache line.
struct alignas(64) ThreadTiming {
    double seconds = 0.0;
    double work = 0.0; // listed pairs handled
};

// The threads' shares of the pair loop.
struct LoadBalance {
    std::vector<double> share;         // fraction of the listed pairs per thread, sums to 1
    std::vector<ThreadTiming> timing;  // written by each thread for itself

    // Equal shares for `threads` threads.
    void reset(int threads);

    // Moves the shares towards the measured speeds (work per second); steps
    // with a missing or zero timing are ignored. Called by one thread while
    // the others wait.
    void update();
};

// Thread t's range of owners holding about share[t] of the listed pairs.
// Every thread computes the same boundaries from the same shares, so the
// ranges tile [0, n) without communication.
OwnerRange ownerRange(const NeighbourList& list, std::size_t n, const std::vector<double>& share, int t);

} // namespace dem
