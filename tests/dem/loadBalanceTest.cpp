// Splitting a step's work among threads: ranges tile the particles, shares
// follow measured speeds.
#include "loadBalance.hpp"

#include <gtest/gtest.h>

#include <numeric>

using namespace dem;

TEST(LoadBalance, RangesTileAllOwnersForAnyShares)
{
    NeighbourList list;
    const std::size_t n = 1000;
    list.start.resize(n + 1);
    for (std::size_t i = 0; i <= n; ++i) list.start[i] = static_cast<std::uint32_t>(i * i / 50); // uneven rows
    for (const std::vector<double>& share :
         {std::vector<double>{1.0}, {0.5, 0.5}, {0.9, 0.1}, {0.02, 0.98}, {0.2, 0.3, 0.5}}) {
        std::uint32_t nextOwner = 0;
        for (int t = 0; t < static_cast<int>(share.size()); ++t) {
            const OwnerRange o = ownerRange(list, n, share, t);
            EXPECT_EQ(o.begin, nextOwner);
            EXPECT_LE(o.begin, o.end);
            // About the share of the pairs (within one row).
            const double pairs = list.start[o.end] - list.start[o.begin];
            EXPECT_NEAR(pairs / list.start[n], share[t], 2.0 * n / 50 / list.start[n]) << "thread " << t;
            nextOwner = o.end;
        }
        EXPECT_EQ(nextOwner, n);
    }
}

TEST(LoadBalance, SharesMoveTowardsMeasuredSpeeds)
{
    LoadBalance b;
    b.reset(2);
    // Thread 1 does the same work in 1.5 times the time: its speed share is 0.4.
    for (int step = 0; step < 60; ++step) {
        const double w0 = b.share[0] * 1000, w1 = b.share[1] * 1000;
        b.timing[0] = {w0 * 1e-9, w0};
        b.timing[1] = {w1 * 1.5e-9, w1};
        b.update();
        EXPECT_NEAR(b.share[0] + b.share[1], 1.0, 1e-12);
    }
    EXPECT_NEAR(b.share[0], 0.6, 1e-3);
    // A missing timing (a thread with nothing to do) changes nothing.
    b.timing[1] = {0.0, 0.0};
    const double before = b.share[0];
    b.update();
    EXPECT_EQ(b.share[0], before);
}

TEST(LoadBalance, AStalledThreadKeepsAMinimumShare)
{
    LoadBalance b;
    b.reset(2);
    for (int step = 0; step < 100; ++step) {
        b.timing[0] = {1e-6, 1000 * b.share[0]};
        b.timing[1] = {1.0, 1000 * b.share[1]}; // preempted: a million times slower
        b.update();
    }
    EXPECT_GE(b.share[1], 0.1 / 2 / 1.05) << "still timed, so it can win work back";
    EXPECT_LT(b.share[1], 0.06);
}
