#include "simulation.hpp"

#include "integrator.hpp"
#include "spinBarrier.hpp"

#include <algorithm>

#ifdef DEM_HAVE_OPENMP
#include <omp.h>
#endif

namespace dem {

namespace {

struct Range {
    std::size_t begin, end;
};

// Each thread kicks the particles it owns in the pair loop (its buffer holds
// their total force); all of them before the first list exists.
Range particleRange(const Simulation& sim, int thread)
{
    const std::vector<std::uint32_t>& split = sim.list.ownerSplit;
    if (split.size() == static_cast<std::size_t>(sim.threads) + 1) return {split[thread], split[thread + 1]};
    return {0, sim.particles.size()};
}

// Bound on the relative displacement of any pair, from the threads' parts.
double pairDisplacement(const std::vector<TopTwo>& perThread)
{
    TopTwo all;
    for (const TopTwo& t : perThread) all.merge(t);
    return all.sum();
}

void rebuildIfNeeded(Simulation& sim)
{
    sim.list.pairDisplacement = pairDisplacement(sim.threadMaxDisplacement);
    sim.list.affine += affineBound(sim.box.shearRate, sim.list.cutoff, sim.dt);
    if (needsRebuild(sim.list)) rebuildNeighbourList(sim.particles, sim.list, sim.box, sim.threads);
}

// The work of thread t in one step, between the synchronisation points that
// the caller provides (serially or inside an OpenMP region).
void firstHalf(Simulation& sim, int t)
{
    const Range r = particleRange(sim, t);
    sim.threadMaxDisplacement[t] = kickDrift(sim.particles, sim.buffers, sim.box, t, sim.dt, r.begin, r.end);
}

// springDt: time over which the tangential springs advance (0 re-evaluates
// the forces of the current springs without advancing them).
void forcesOf(Simulation& sim, int t, bool measure, double springDt)
{
    ContactSums* s = nullptr;
    if (measure) {
        sim.threadSums[t] = ContactSums{};
        s = &sim.threadSums[t];
    }
    computePairForces(sim.particles, sim.list, sim.box, sim.contact, springDt, sim.buffers, t, s);
}

void secondHalf(Simulation& sim, int t)
{
    const Range r = particleRange(sim, t);
    reduceAndKick(sim.particles, sim.buffers, sim.list, t, sim.dt, r.begin, r.end);
}

void collectSums(const Simulation& sim, ContactSums* sums)
{
    if (!sums) return;
    *sums = ContactSums{};
    for (int t = 0; t < sim.threads; ++t) sums->merge(sim.threadSums[t]);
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
    sim.threadMaxDisplacement.assign(sim.threads, TopTwo{});
    sim.threadSums.assign(sim.threads, ContactSums{});
    // The ownership split depends on the thread count: rebuild (keeping the
    // contact history) before the next force evaluation. Callers follow with
    // refreshForces(), since the resized buffers hold no forces.
    requestRebuild(sim.list);
}

void refreshForces(Simulation& sim)
{
    rebuildNeighbourList(sim.particles, sim.list, sim.box, sim.threads);
    sim.buffers.clear();
    for (int t = 0; t < sim.threads; ++t) forcesOf(sim, t, false, 0.0);
    for (int t = 0; t < sim.threads; ++t) {
        const Range r = particleRange(sim, t);
        addGhostForces(sim.buffers, sim.list, t, r.begin, r.end);
    }
}

void advance(Simulation& sim, std::uint64_t steps, ContactSums* sums)
{
#ifdef DEM_HAVE_OPENMP
    if (sim.threads > 1 && steps > 0) {
        // The threads' ranges come from the list: build one if there is none.
        if (sim.list.ownerSplit.size() != static_cast<std::size_t>(sim.threads) + 1) refreshForces(sim);
        // One parallel region for all the steps and two barriers per step:
        // the second kick of a step and the first of the next touch only the
        // thread's own particles, so they follow each other without a sync.
        SpinBarrier barrier(sim.threads);
#pragma omp parallel num_threads(sim.threads)
        {
            const int t = omp_get_thread_num();
            // Each thread keeps the same (deterministic) copy of the affine
            // bound, so deciding on a rebuild needs no extra synchronisation.
            double affine = sim.list.affine;
            for (std::uint64_t s = 0; s < steps; ++s) {
                const bool measure = sums != nullptr && s + 1 == steps;
                if (t == 0) sim.box.advance(sim.dt); // nobody reads the offset before the barrier
                firstHalf(sim, t);
                barrier.wait();
                // Everyone has added this thread's ghost forces (last step's
                // kick): clear them before the list may change.
                clearGhostForces(sim.buffers, sim.list, t);
                const double moved = pairDisplacement(sim.threadMaxDisplacement);
                affine += affineBound(sim.box.shearRate, sim.list.cutoff, sim.dt);
                if (!sim.list.valid || moved + affine >= sim.list.skin) {
                    if (t == 0) beginRebuild(sim.particles, sim.list, sim.box, sim.threads);
                    barrier.wait();
                    buildRows(sim.particles, sim.list, sim.box, t);
                    barrier.wait();
                    if (t == 0) finishRebuild(sim.particles, sim.list, sim.threads);
                    barrier.wait();
                    affine = 0.0;
                }
                forcesOf(sim, t, measure, sim.dt);
                barrier.wait();
                secondHalf(sim, t);
            }
            barrier.wait();
            if (t == 0) {
                sim.list.affine = affine;
                sim.list.pairDisplacement = pairDisplacement(sim.threadMaxDisplacement);
            }
        }
        sim.time += sim.dt * static_cast<double>(steps);
        sim.steps += steps;
        collectSums(sim, sums);
        return;
    }
#endif
    for (std::uint64_t s = 0; s < steps; ++s) {
        const bool measure = sums != nullptr && s + 1 == steps;
        sim.box.advance(sim.dt);
        firstHalf(sim, 0);
        rebuildIfNeeded(sim);
        forcesOf(sim, 0, measure, sim.dt);
        secondHalf(sim, 0);
        sim.time += sim.dt;
        ++sim.steps;
    }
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
