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

ReferenceFlow referenceFlow(const Simulation& sim)
{
    return sim.fitReferenceFlow ? sim.reference : ReferenceFlow{sim.box.shearRate, 0.0};
}

// At every rebuild, as the displacements restart from zero.
void refitReferenceFlow(Simulation& sim)
{
    if (sim.fitReferenceFlow) sim.reference = fittedReferenceFlow(sim.particles);
}

bool finite(FixedPointScale u) { return u.force > 0.0 && u.torque > 0.0; }

[[noreturn]] void blewUp(const Simulation& sim)
{
    throw std::runtime_error("non-finite particle velocity at step " + std::to_string(sim.steps) +
                             ": the run has blown up (try a smaller time step)");
}

// All threads' ranges for the next step, from the shares (read after a sync,
// while no thread changes them).
void rangesFor(const Simulation& sim, std::vector<OwnerRange>& ranges)
{
    for (int u = 0; u < sim.threads; ++u) ranges[u] = ownerRange(sim.list, sim.particles.size(), sim.balance.share, u);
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
    std::vector<OwnerRange> ranges = sim.ranges; // of the forces held
    FixedPointScale units = sim.buffers.units;
    double affine = sim.list.affine;
    std::uint64_t done = 0;
    for (; done < steps; ++done) {
        const bool measure = measureLast && done + 1 == steps;
        if (t == 0) sim.box.advance(sim.dt); // nobody reads the offset before the barrier
        // A thread kicks the owners of its pairs: it alone reads their data
        // in the pair loop, apart from the partner bands of other threads.
        const OwnerRange mine = ranges[t];
        const ReferenceFlow flow = referenceFlow(sim); // changes only at rebuilds, after a sync
        collectForces(sim.buffers, sim.list, t, ranges, false);
        sim.kickSummary[t] = kickDrift(sim.particles, sim.buffers, units, flow, sim.gravity, t, sim.dt,
                                       mine.begin, mine.end, done > 0);
        sync();

        const KickSummary moved = mergedKicks(sim.kickSummary);
        affine += affineBound(flow.rate, sim.list.cutoff, sim.dt);
        if (needsRebuild(sim.list, moved.displacement.sum(), affine)) {
            if (t == 0) beginRebuild(sim.particles, sim.list, sim.box, sim.threads);
            sync();
            buildRows(sim.particles, sim.list, sim.box, t);
            sync();
            if (t == 0) {
                finishRebuild(sim.particles, sim.list);
                refitReferenceFlow(sim);
            }
            sync();
            affine = 0.0;
        }
        units = unitsFor(sim, moved.maxSpeed2);
        if (!finite(units)) break;
        rangesFor(sim, ranges);

        // Owners new to this thread (the shares moved) have no cleared forces yet.
        const OwnerRange pairs = ranges[t];
        if (pairs.begin < mine.begin) sim.buffers.clear(t, pairs.begin, std::min(mine.begin, pairs.end));
        if (pairs.end > mine.end) sim.buffers.clear(t, std::max(mine.end, pairs.begin), pairs.end);
        const Clock::time_point pairStart = timed ? Clock::now() : Clock::time_point{};
        ContactSums* s = nullptr;
        if (measure) {
            sim.threadSums[t] = ContactSums{};
            s = &sim.threadSums[t];
        }
        computePairForces(sim.particles, sim.list, sim.box, sim.contact, sim.dt, units, sim.buffers, t,
                          pairs.begin, pairs.end, s);
        if (timed)
            sim.balance.timing[t] = {secondsBetween(pairStart, Clock::now()),
                                     static_cast<double>(sim.list.start[pairs.end] - sim.list.start[pairs.begin])};
        sync();
        if (t == 0 && timed) sim.balance.update(); // the others read the shares after the next sync
    }
    collectForces(sim.buffers, sim.list, t, ranges, true);
    kick(sim.particles, sim.buffers, units, sim.gravity, t, sim.dt, ranges[t].begin, ranges[t].end);
    sync();
    if (t == 0) {
        sim.ranges = ranges;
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
    sim.ranges.clear();
}

void refreshForces(Simulation& sim)
{
    // Buffers sized for another thread or particle count (or never sized).
    const auto& f = sim.buffers.force;
    if (f.size() != static_cast<std::size_t>(sim.threads) || f[0].size() != sim.particles.size())
        setThreads(sim, sim.threads);
    rebuildNeighbourList(sim.particles, sim.list, sim.box);
    refitReferenceFlow(sim);
    sim.buffers.clear();
    double maxSpeed2 = 0.0;
    for (const Vec3& v : sim.particles.velocity) maxSpeed2 = maxKeepingNaN(maxSpeed2, norm2(v));
    const FixedPointScale units = unitsFor(sim, maxSpeed2);
    if (!finite(units)) blewUp(sim);
    sim.ranges.resize(sim.threads);
    rangesFor(sim, sim.ranges);
    for (int t = 0; t < sim.threads; ++t)
        computePairForces(sim.particles, sim.list, sim.box, sim.contact, 0.0, units, sim.buffers, t,
                          sim.ranges[t].begin, sim.ranges[t].end, nullptr);
    for (int t = 0; t < sim.threads; ++t) collectForces(sim.buffers, sim.list, t, sim.ranges, true);
    sim.buffers.units = units;
}

void advance(Simulation& sim, std::uint64_t steps, ContactSums* sums)
{
    if (steps == 0) return;
    if (sim.ranges.size() != static_cast<std::size_t>(sim.threads)) refreshForces(sim);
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
