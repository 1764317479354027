#pragma once
// Splits the owners of the neighbour list among threads so that they finish
// their part of a step together. The two CPUs of a shared virtual machine do
// not run equally fast (one was measured up to 30 % slower for minutes), so
// each thread's share of the listed pairs follows its measured speed. Forces
// are summed in fixed point (fixedPoint.hpp): the split changes no result.
#include "neighbourList.hpp"

#include <cstdint>
#include <vector>

namespace dem {

struct OwnerRange {
    std::uint32_t begin = 0, end = 0;
};

// One thread's work in the last step, on its own cache line.
struct alignas(64) ThreadTiming {
    double seconds = 0.0; // time spent kicking and in the pair loop
    double pairs = 0.0;   // listed pairs of its owners
};

struct LoadBalance {
    std::vector<double> share;         // fraction of the listed pairs per thread, sums to 1
    std::vector<ThreadTiming> timing;  // written by each thread for itself

    // Equal shares for `threads` threads.
    void reset(int threads);

    // Moves the shares towards the measured speeds (pairs per second); steps
    // with a missing or zero timing are ignored. Called by one thread while
    // the others wait.
    void update();
};

// Owners of thread t: a contiguous range holding about share[t] of the
// listed pairs. Every thread computes the same boundaries from the same
// shares, so the ranges tile [0, n) without communication.
OwnerRange ownerRange(const NeighbourList& list, std::size_t n, const std::vector<double>& share, int t);

} // namespace dem
