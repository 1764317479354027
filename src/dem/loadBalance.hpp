#pragma once
// Splits the work of a step among threads so that they finish each phase
// together. The kick (per particle) and the pair loop (per listed pair) are
// balanced separately: each is followed by a barrier, and their costs per
// thread differ (a thread's particles are partners of a lower thread's pairs
// at the slab faces, and rows are longer at the bottom of the box, where
// pairs across the Lees-Edwards face are listed). The two CPUs of a shared
// virtual machine do not run equally fast either (one was measured up to
// 30 % slower for minutes), so each share follows the thread's measured
// speed. Forces are summed in fixed point (fixedPoint.hpp): no split changes
// any result.
#include "neighbourList.hpp"

#include <cstdint>
#include <vector>

namespace dem {

struct OwnerRange {
    std::uint32_t begin = 0, end = 0;
};

// One thread's work in one phase of the last step, on its own cache line.
struct alignas(64) ThreadTiming {
    double seconds = 0.0;
    double work = 0.0; // particles kicked or listed pairs handled
};

// The shares of one phase.
struct PhaseBalance {
    std::vector<double> share;         // fraction of the phase's work per thread, sums to 1
    std::vector<ThreadTiming> timing;  // written by each thread for itself

    // Equal shares for `threads` threads.
    void reset(int threads);

    // Moves the shares towards the measured speeds (work per second); steps
    // with a missing or zero timing are ignored. Called by one thread while
    // the others wait.
    void update();
};

struct LoadBalance {
    PhaseBalance kick, pairs;

    void reset(int threads)
    {
        kick.reset(threads);
        pairs.reset(threads);
    }
    void update()
    {
        kick.update();
        pairs.update();
    }
};

// Thread t's part of [0, n) holding about share[t] of the particles.
// Every thread computes the same boundaries from the same shares, so the
// ranges tile [0, n) without communication.
OwnerRange particleRange(std::size_t n, const std::vector<double>& share, int t);

// The same holding about share[t] of the listed pairs (owners are contiguous).
OwnerRange ownerRange(const NeighbourList& list, std::size_t n, const std::vector<double>& share, int t);

} // namespace dem
