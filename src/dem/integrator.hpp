#pragma once
// Velocity Verlet for translation and rotation (as LAMMPS' fix nve/sphere):
//   v += dt/2 F/m, w += dt/2 T/I, x += dt v   (kickDrift)
//   forces at the new positions with the half-step velocities
//   v += dt/2 F/m, w += dt/2 T/I               (kick)
// Between two steps nothing reads the full-step velocities, so the second
// half-kick of a step and the first of the next are one kick of dt F/m;
// a separate half-kick ends a run of steps.
// Every pass works on a particle range so threads can split the arrays.
#include "forces.hpp"
#include "leesEdwardsBox.hpp"
#include "loadBalance.hpp"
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

// The larger of a and b, NaN if either is NaN (std::max drops a NaN in b):
// a non-finite velocity must reach the check that stops a blown-up run.
inline double maxKeepingNaN(double a, double b) { return (a != a || a >= b) ? a : b; }

// Per-thread result of a kick pass, on its own cache line.
struct alignas(64) KickSummary {
    TopTwo displacement; // largest displacements since the last list build
    double maxSpeed2 = 0.0; // largest |v|^2 after the kick (bounds the next contact forces)

    void merge(const KickSummary& o)
    {
        displacement.merge(o.displacement);
        maxSpeed2 = maxKeepingNaN(maxSpeed2, o.maxSpeed2);
    }
};

// Thread `self` kicks the particles [begin, end). The forces on them are in
// the buffers of the threads whose pairs involve them; buffer u holds
// entries only from the first owner of its pairs on (partners follow their
// owner), pairRanges[u].begin. collectForces moves them all into buffer
// `self`, leaving the others zero there.
void collectForces(ForceBuffers& buffers, int self, std::size_t begin, std::size_t end,
                   const std::vector<OwnerRange>& pairRanges);

// `units` are those of the forces in the buffers.
//
// After collectForces: the second half-kick of the last step (if
// `finishStep`) and the first of the next as one, and the drift, then clears
// buffer `self` over [begin, end) for the next force evaluation. No wrapping:
// that waits for the next rebuild. Accumulates each particle's displacement
// relative to the streaming flow.
KickSummary kickDrift(Particles& particles, ForceBuffers& buffers, FixedPointScale units,
                      const LeesEdwardsBox& box, int self, double dt, std::size_t begin, std::size_t end,
                      bool finishStep);

// After collectForces: the second half-kick only (velocities at full step,
// for measurements); the forces stay in buffer `self` for the next kickDrift.
void kick(Particles& particles, const ForceBuffers& buffers, FixedPointScale units, int self, double dt,
          std::size_t begin, std::size_t end);

} // namespace dem
