#include "simulation.hpp"

#include "integrator.hpp"
#include "spinBarrier.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#ifdef DEM_HAVE_OPENMP
#include <omp.h>
#endif

namespace dem {

namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double>(b - a).count();
}

KickSummary mergedKicks(const std::vector<KickSummary>& perThread)
{
    KickSummary all;
    for (const KickSummary& k : perThread) all.merge(k);
    return all;
}

void collectSums(const Simulation& sim, ContactSums* sums)
{
    if (!sums) return;
    *sums = ContactSums{};
    for (int t = 0; t < sim.threads; ++t) sums->merge(sim.threadSums[t]); // counts and maxima
    addOwnerSums(sim.buffers, 0, sim.particles.size(), *sums);
}

FixedPointScale unitsFor(const Simulation& sim, double maxSpeed2)
{
    return forceUnits(sim.contact, sim.box, std::sqrt(maxSpeed2), sim.list.maxPairs);
}

bool finite(FixedPointScale u) { return u.force > 0.0 && u.torque > 0.0; }

[[noreturn]] void blewUp(const Simulation& sim)
{
    throw std::runtime_error("non-finite particle velocity at step " + std::to_string(sim.steps) +
                             ": the run has blown up (try a smaller time step)");
}

// All threads' ranges for the next step, from the shares (read after a sync,
// while no thread changes them).
void rangesFor(const Simulation& sim, std::vector<OwnerRange>& pairs, std::vector<OwnerRange>& kicks)
{
    const std::size_t n = sim.particles.size();
    for (int u = 0; u < sim.threads; ++u) {
        pairs[u] = ownerRange(sim.list, n, sim.balance.pairs.share, u);
        kicks[u] = particleRange(n, sim.balance.kick.share, u);
    }
}

// The steps of thread t of sim.threads; `sync` is a barrier of all of them
// (nothing with one thread). Every decision (rebuild, force units, ranges) is
// computed by each thread from the same shared values, so all take the same
// branches without extra synchronisation. Returns the steps done: fewer than
// asked only if the run blew up.
template <class Sync>
std::uint64_t runSteps(Simulation& sim, std::uint64_t steps, bool measureLast, int t, Sync&& sync)
{
    const bool timed = sim.threads > 1;
    std::vector<OwnerRange> pairs = sim.pairRanges, kicks = sim.kickRanges; // of the forces held
    FixedPointScale units = sim.buffers.units;
    double affine = sim.list.affine;
    std::uint64_t done = 0;
    for (; done < steps; ++done) {
        const bool measure = measureLast && done + 1 == steps;
        if (t == 0) sim.box.advance(sim.dt); // nobody reads the offset before the barrier
        const OwnerRange kicked = kicks[t];
        const Clock::time_point kickStart = timed ? Clock::now() : Clock::time_point{};
        collectForces(sim.buffers, t, kicked.begin, kicked.end, pairs);
        sim.kickSummary[t] = kickDrift(sim.particles, sim.buffers, units, sim.box, t, sim.dt, kicked.begin,
                                       kicked.end, done > 0);
        if (timed) sim.balance.kick.timing[t] = {secondsBetween(kickStart, Clock::now()),
                                                 static_cast<double>(kicked.end - kicked.begin)};
        sync();

        const KickSummary moved = mergedKicks(sim.kickSummary);
        affine += affineBound(sim.box.shearRate, sim.list.cutoff, sim.dt);
        if (needsRebuild(sim.list, moved.displacement.sum(), affine)) {
            if (t == 0) beginRebuild(sim.particles, sim.list, sim.box, sim.threads);
            sync();
            buildRows(sim.particles, sim.list, sim.box, t);
            sync();
            if (t == 0) finishRebuild(sim.particles, sim.list);
            sync();
            affine = 0.0;
        }
        units = unitsFor(sim, moved.maxSpeed2);
        if (!finite(units)) break;
        rangesFor(sim, pairs, kicks);

        const OwnerRange mine = pairs[t];
        const Clock::time_point pairStart = timed ? Clock::now() : Clock::time_point{};
        ContactSums* s = nullptr;
        if (measure) {
            sim.threadSums[t] = ContactSums{};
            s = &sim.threadSums[t];
        }
        computePairForces(sim.particles, sim.list, sim.box, sim.contact, sim.dt, units, sim.buffers, t,
                          mine.begin, mine.end, s);
        if (timed)
            sim.balance.pairs.timing[t] = {secondsBetween(pairStart, Clock::now()),
                                           static_cast<double>(sim.list.start[mine.end] - sim.list.start[mine.begin])};
        sync();
        if (t == 0 && timed) sim.balance.update(); // the others read the shares after the next sync
    }
    collectForces(sim.buffers, t, kicks[t].begin, kicks[t].end, pairs);
    kick(sim.particles, sim.buffers, units, t, sim.dt, kicks[t].begin, kicks[t].end);
    sync();
    if (t == 0) {
        sim.pairRanges = pairs;
        sim.kickRanges = kicks;
        sim.buffers.units = units;
        sim.list.affine = affine;
        sim.time += sim.dt * static_cast<double>(done);
        sim.steps += done;
    }
    return done;
}

} // namespace

int availableThreads(int requested)
{
#ifdef DEM_HAVE_OPENMP
    return std::max(1, requested);
#else
    (void)requested;
    return 1;
#endif
}

void setThreads(Simulation& sim, int threads)
{
    sim.threads = availableThreads(threads);
    sim.buffers.resize(sim.threads, sim.particles.size());
    sim.kickSummary.assign(sim.threads, KickSummary{});
    sim.threadSums.assign(sim.threads, ContactSums{});
    sim.balance.reset(sim.threads);
    // The resized buffers hold no forces: callers follow with refreshForces()
    // (advance() does it if they did not).
    sim.pairRanges.clear();
    sim.kickRanges.clear();
}

void refreshForces(Simulation& sim)
{
    // Buffers sized for another thread or particle count (or never sized).
    const auto& f = sim.buffers.force;
    if (f.size() != static_cast<std::size_t>(sim.threads) || f[0].size() != sim.particles.size())
        setThreads(sim, sim.threads);
    rebuildNeighbourList(sim.particles, sim.list, sim.box);
    sim.buffers.clear();
    double maxSpeed2 = 0.0;
    for (const Vec3& v : sim.particles.velocity) maxSpeed2 = maxKeepingNaN(maxSpeed2, norm2(v));
    const FixedPointScale units = unitsFor(sim, maxSpeed2);
    if (!finite(units)) blewUp(sim);
    sim.pairRanges.resize(sim.threads);
    sim.kickRanges.resize(sim.threads);
    rangesFor(sim, sim.pairRanges, sim.kickRanges);
    for (int t = 0; t < sim.threads; ++t)
        computePairForces(sim.particles, sim.list, sim.box, sim.contact, 0.0, units, sim.buffers, t,
                          sim.pairRanges[t].begin, sim.pairRanges[t].end, nullptr);
    for (int t = 0; t < sim.threads; ++t)
        collectForces(sim.buffers, t, sim.kickRanges[t].begin, sim.kickRanges[t].end, sim.pairRanges);
    sim.buffers.units = units;
}

void advance(Simulation& sim, std::uint64_t steps, ContactSums* sums)
{
    if (steps == 0) return;
    if (sim.pairRanges.size() != static_cast<std::size_t>(sim.threads)) refreshForces(sim);
    std::uint64_t done = 0;
#ifdef DEM_HAVE_OPENMP
    if (sim.threads > 1) {
        // One parallel region for all the steps and two barriers per step.
        SpinBarrier barrier(sim.threads);
#pragma omp parallel num_threads(sim.threads)
        {
            const int t = omp_get_thread_num();
            const std::uint64_t mine = runSteps(sim, steps, sums != nullptr, t, [&] { barrier.wait(); });
            if (t == 0) done = mine;
        }
    } else
#endif
    {
        done = runSteps(sim, steps, sums != nullptr, 0, [] {});
    }
    if (done < steps) blewUp(sim);
    collectSums(sim, sums);
}

void step(Simulation& sim, ContactSums* sums) { advance(sim, 1, sums); }

void startShear(Simulation& sim, double shearRate)
{
    // Peculiar velocities are measured against the old profile before it changes.
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        const double z = sim.particles.position[i].z;
        sim.particles.velocity[i] -= streamingVelocity(sim.box, z);
        sim.particles.omega[i] = Vec3{0, 0, 0};
    }
    sim.box.shearRate = shearRate;
    sim.box.offset = 0.0;
    for (std::size_t i = 0; i < sim.particles.size(); ++i)
        sim.particles.velocity[i] += streamingVelocity(sim.box, sim.particles.position[i].z);
    refreshForces(sim);
}

} // namespace dem
