#pragma once
// Pair-force loop over the neighbour list. Each thread accumulates into its
// own force/torque buffer (no atomics, no races). A thread's buffer holds, for
// the particles it kicks, the total force once the ghost forces of the lower
// threads are added in a fixed order, so a run is bit-reproducible for a
// given thread count.
#include "contactBatch.hpp"
#include "contactLaw.hpp"
#include "leesEdwardsBox.hpp"
#include "neighbourList.hpp"
#include "particles.hpp"

#include <algorithm>
#include <vector>

namespace dem {

struct ForceBuffers {
    std::vector<std::vector<Vec3>> force;  // [thread][particle]
    std::vector<std::vector<Vec3>> torque;
    std::vector<ContactBatch> batch;       // [thread] scratch, reused every step

    void clear()
    {
        for (auto& f : force) std::fill(f.begin(), f.end(), Vec3{0, 0, 0});
        for (auto& t : torque) std::fill(t.begin(), t.end(), Vec3{0, 0, 0});
    }

    void resize(int nThreads, std::size_t n)
    {
        force.assign(nThreads, std::vector<Vec3>(n, Vec3{0, 0, 0}));
        torque.assign(nThreads, std::vector<Vec3>(n, Vec3{0, 0, 0}));
        batch.resize(nThreads);
    }
};

// Contact sums needed by the measurements (Eq. 2 contact part, Z, overlap).
// Cache-line aligned: each thread accumulates its own copy during a step.
struct alignas(64) ContactSums {
    Tensor3 virial;          // sum over contacts of r_ij F_ij
    std::size_t contacts = 0;
    double overlapSum = 0.0;
    double overlapMax = 0.0;

    void merge(const ContactSums& o)
    {
        virial += o.virial;
        contacts += o.contacts;
        overlapSum += o.overlapSum;
        overlapMax = overlapMax > o.overlapMax ? overlapMax : o.overlapMax;
    }
};

// Adds the forces of the pairs owned by thread `thread` to its buffers, which
// must be zero on entry over its range and its ghosts (kickDrift and
// clearGhostForces leave them so). With `sums` non-null the contact sums are
// accumulated.
void computePairForces(const Particles& particles, NeighbourList& list,
                       const LeesEdwardsBox& box, const ContactParameters& contact,
                       double dt, ForceBuffers& buffers, int thread, ContactSums* sums);

} // namespace dem
