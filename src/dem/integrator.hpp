#pragma once
// Velocity Verlet for translation and rotation (as LAMMPS' fix nve/sphere):
//   v += dt/2 F/m, w += dt/2 T/I, x += dt v   (kickDrift)
//   forces at the new positions with the half-step velocities
//   v += dt/2 F/m, w += dt/2 T/I               (kick)
// Both halves work on a particle range so threads can split the arrays.
#include "forces.hpp"
#include "leesEdwardsBox.hpp"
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

// First half-kick and drift of particles [begin, end) using the total force
// in buffer 0, which it clears for the next force evaluation (no wrapping:
// that waits for the next rebuild). Accumulates each particle's displacement
// relative to the streaming flow and returns the two largest (feeds the
// neighbour-list rebuild criterion).
TopTwo kickDrift(Particles& particles, ForceBuffers& buffers, const LeesEdwardsBox& box,
                 double dt, std::size_t begin, std::size_t end);

// Sums the per-thread buffers into buffer 0 for [begin, end) (fixed order, so
// deterministic; buffers 1.. are cleared) and applies the second half-kick.
void reduceAndKick(Particles& particles, ForceBuffers& buffers, double dt,
                   std::size_t begin, std::size_t end);

// Only the reduction (used after a fresh force evaluation without a step).
void reduceForces(ForceBuffers& buffers, std::size_t begin, std::size_t end);

} // namespace dem
