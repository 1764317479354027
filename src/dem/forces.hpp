#pragma once
// Pair-force loop over the neighbour list. Each thread accumulates into its
// own force/torque buffer (no atomics, no races), in fixed point (see
// fixedPoint.hpp): whatever the split of the pairs among threads, the sums
// are exact, so a run is bit-identical for any thread count.
#include "contactBatch.hpp"
#include "contactLaw.hpp"
#include "fixedPoint.hpp"
#include "leesEdwardsBox.hpp"
#include "neighbourList.hpp"
#include "particles.hpp"

#include <algorithm>
#include <vector>

namespace dem {

// Contact sums of one owner's pairs at a measured step. Summed over owners
// in index order afterwards, so the stress does not depend on how the
// owners were split among threads either.
struct OwnerSums {
    Tensor3 virial;
    double overlapSum = 0.0;
};

struct ForceBuffers {
    std::vector<std::vector<FixedVec3>> force;  // [thread][particle]
    std::vector<std::vector<FixedVec3>> torque;
    std::vector<ContactBatch> batch;            // [thread] scratch, reused every step
    std::vector<OwnerSums> ownerSums;           // [particle], filled at measured steps
    FixedPointScale units;                      // of the forces held

    void clear()
    {
        for (auto& f : force) std::fill(f.begin(), f.end(), FixedVec3{0, 0, 0});
        for (auto& t : torque) std::fill(t.begin(), t.end(), FixedVec3{0, 0, 0});
    }

    // Clears buffer `thread` over particles [begin, end).
    void clear(int thread, std::size_t begin, std::size_t end)
    {
        std::fill(force[thread].begin() + begin, force[thread].begin() + end, FixedVec3{0, 0, 0});
        std::fill(torque[thread].begin() + begin, torque[thread].begin() + end, FixedVec3{0, 0, 0});
    }

    void resize(int nThreads, std::size_t n)
    {
        force.assign(nThreads, std::vector<FixedVec3>(n, FixedVec3{0, 0, 0}));
        torque.assign(nThreads, std::vector<FixedVec3>(n, FixedVec3{0, 0, 0}));
        batch.resize(nThreads);
        ownerSums.assign(n, OwnerSums{});
    }
};

// Contact sums needed by the measurements (Eq. 2 contact part, Z, overlap).
// Cache-line aligned: each thread accumulates its own count and maximum
// during a step; virial and overlap sums come from addOwnerSums.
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

// Adds the forces of the pairs of owners [ownerBegin, ownerEnd), in
// fixed-point `units`, to buffer `thread`, which must be zero over those
// owners on entry (kickDrift leaves it so); over their partner bands
// (partnerBands) it is cleared first. Elsewhere the buffer is left as it
// was. With `sums` non-null the contacts are counted into it and each
// owner's virial and overlap sum are written to buffers.ownerSums (see
// addOwnerSums).
void computePairForces(const Particles& particles, NeighbourList& list, const LeesEdwardsBox& box,
                       const ContactParameters& contact, double dt, FixedPointScale units,
                       ForceBuffers& buffers, int thread, std::uint32_t ownerBegin, std::uint32_t ownerEnd,
                       ContactSums* sums);

// Adds the owner sums of [begin, end), in index order, to `sums`.
void addOwnerSums(const ForceBuffers& buffers, std::size_t begin, std::size_t end, ContactSums& sums);

// Fixed-point units for the contacts of particles whose speeds are at most
// maxSpeed (the Lees-Edwards velocity jump is added here) and that have at
// most maxContacts contacts each. Zero when no finite unit exists
// (non-finite velocities: the run has blown up).
FixedPointScale forceUnits(const ContactParameters& contact, const LeesEdwardsBox& box, double maxSpeed,
                           std::uint32_t maxContacts);

} // namespace dem
