#include "loadBalance.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

namespace {

// Weight of the newest measurement: a step lasts tens of microseconds and a
// timer interrupt or a neighbour's burst can distort one, so shares follow a
// change of speed over about five steps instead of jumping with each step.
constexpr double responsiveness = 0.2;

// No thread's share falls below this fraction of an equal share, so a thread
// delayed once (preempted) keeps work and is timed again.
constexpr double minimumShareFraction = 0.1;

// Sum of the shares of the threads before `upTo`, term by term in the same
// order for every thread (so all compute the same boundary).
double shareBefore(const std::vector<double>& share, int upTo)
{
    double before = 0.0;
    for (int u = 0; u < upTo; ++u) before += share[u];
    return before;
}

} // namespace

void LoadBalance::reset(int threads)
{
    share.assign(threads, 1.0 / threads);
    timing.assign(threads, ThreadTiming{});
}

void LoadBalance::update()
{
    const std::size_t n = share.size();
    double total = 0.0;
    for (const ThreadTiming& t : timing) {
        if (!(t.seconds > 0.0) || !(t.work > 0.0)) return;
        total += t.work / t.seconds;
    }
    const double floor = minimumShareFraction / static_cast<double>(n);
    double sum = 0.0;
    for (std::size_t t = 0; t < n; ++t) {
        const double target = timing[t].work / timing[t].seconds / total;
        share[t] = std::max(floor, share[t] + responsiveness * (target - share[t]));
        sum += share[t];
    }
    for (double& s : share) s /= sum;
}

OwnerRange ownerRange(const NeighbourList& list, std::size_t n, const std::vector<double>& share, int t)
{
    const auto count = static_cast<std::uint32_t>(n);
    const int threads = static_cast<int>(share.size());
    if (threads <= 1 || list.start.size() != n + 1) return {0, count};
    const double pairs = static_cast<double>(list.start.back());
    // First owner whose pairs start at or after the threads' share before it.
    const auto boundary = [&](int upTo) -> std::uint32_t {
        if (upTo <= 0) return 0;
        if (upTo >= threads) return count;
        const double target = shareBefore(share, upTo) * pairs;
        const auto it = std::lower_bound(list.start.begin(), list.start.end() - 1, target,
                                         [](std::uint32_t s, double v) { return static_cast<double>(s) < v; });
        return static_cast<std::uint32_t>(it - list.start.begin());
    };
    return {boundary(t), boundary(t + 1)};
}

} // namespace dem
