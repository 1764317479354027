#pragma once
// Velocity Verlet for translation and rotation (as LAMMPS' fix nve/sphere):
//   v += dt/2 F/m, w += dt/2 T/I, x += dt v   (kickDrift)
//   forces at the new positions with the half-step velocities
//   v += dt/2 F/m, w += dt/2 T/I               (kick)
// Both halves work on a particle range so threads can split the arrays.
#include "forces.hpp"
#include "leesEdwardsBox.hpp"
#include "neighbourList.hpp"
#include "particles.hpp"

namespace dem {

// The two largest values seen (of particle displacements): their sum bounds
// how much any pair has moved apart or together.
struct TopTwo {
    double first = 0.0, second = 0.0;
    void add(double v)
    {
        if (v > first) {
            second = first;
            first = v;
        } else if (v > second) {
            second = v;
        }
    }
    void merge(const TopTwo& o)
    {
        add(o.first);
        add(o.second);
    }
    double sum() const { return first + second; }
};

// Thread `self` kicks and drifts the particles it owns in the pair loop,
// [begin, end) = [ownerSplit[self], ownerSplit[self+1]); its buffer holds
// their total force.

// First half-kick and drift of particles [begin, end) using the total force
// in buffer `self`, which it clears for the next force evaluation (no
// wrapping: that waits for the next rebuild). Accumulates each particle's
// displacement relative to the streaming flow and returns the two largest
// (feeds the neighbour-list rebuild criterion).
TopTwo kickDrift(Particles& particles, ForceBuffers& buffers, const LeesEdwardsBox& box, int self,
                 double dt, std::size_t begin, std::size_t end);

// Adds the forces that lower threads computed on thread `self`'s particles
// [begin, end) (their ghosts) to its buffer, in a fixed order (deterministic).
void addGhostForces(ForceBuffers& buffers, const NeighbourList& list, int self, std::size_t begin,
                    std::size_t end);

// Zeroes thread `self`'s ghost entries once the owners have added them (and
// before the list changes), so its buffer is clean for the next pair loop.
void clearGhostForces(ForceBuffers& buffers, const NeighbourList& list, int self);

// addGhostForces, then the second half-kick of [begin, end).
void reduceAndKick(Particles& particles, ForceBuffers& buffers, const NeighbourList& list, int self,
                   double dt, std::size_t begin, std::size_t end);

} // namespace dem
