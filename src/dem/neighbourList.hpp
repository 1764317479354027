#pragma once
// Verlet neighbour list with a skin, built from a cell grid after sorting the
// particles by cell (neighbours then sit close in memory). Each listed pair
// (i < j) owns its tangential spring, which is handed over from the previous
// list at every rebuild so contact history survives rebuilds, re-sorting and
// Lees-Edwards face crossings (pairs are matched by particle, not by image).
#include "leesEdwardsBox.hpp"
#include "particles.hpp"

#include <cstdint>
#include <vector>

namespace dem {

struct NeighbourList {
    double skin = 0.3;
    double cutoff = 1.3;            // diameter + skin

    // Compressed rows: partners of owner i are partner[start[i] .. start[i+1]).
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> partner;
    std::vector<std::uint8_t> image; // image code of each pair (see ImageTable)
    std::vector<Vec3> history;      // tangential spring u_t of each listed pair

    // Upper bound on how much any pair separation may have changed since the
    // last build; the list is rebuilt before it can exceed the skin.
    double travelled = 0.0;
    bool valid = false;
    std::size_t builds = 0;
    bool usedCells = false;         // false: small box, all-pairs search

    // Thread t handles owners [ownerSplit[t], ownerSplit[t+1]) (equal pair counts).
    std::vector<std::uint32_t> ownerSplit;

    // Scratch kept between rebuilds so rebuilding does not allocate once warm.
    struct OldPair {
        std::uint32_t a, b;
        Vec3 h;
    };
    std::vector<OldPair> oldPairs;
    std::vector<std::uint32_t> oldStart, cellOf, cellStart, order, newIndex;
    std::vector<Vec3> permuteScratch;
    std::vector<std::uint32_t> idScratch;
    std::vector<OldPair> oldSorted;
};

inline bool needsRebuild(const NeighbourList& list)
{
    return !list.valid || list.travelled >= list.skin;
}

// Adds one time step's worth of possible pair-separation change: each particle
// moved by at most maxPeculiarSpeed*dt relative to the streaming flow, and the
// flow itself shears pairs within the cutoff apart by at most shearRate*cutoff*dt.
inline double motionBound(double maxPeculiarSpeed, double shearRate, double cutoff, double dt)
{
    return (2.0 * maxPeculiarSpeed + std::fabs(shearRate) * cutoff) * dt;
}

inline void accountMotion(NeighbourList& list, double maxPeculiarSpeed, double shearRate, double dt)
{
    list.travelled += motionBound(maxPeculiarSpeed, shearRate, list.cutoff, dt);
}

void setSkin(NeighbourList& list, double diameter, double skin);

// Wraps particles and the image offset into the box, sorts particles by cell,
// rebuilds the list and carries the contact history over.
void rebuildNeighbourList(Particles& particles, NeighbourList& list,
                          LeesEdwardsBox& box, int nThreads);

} // namespace dem
