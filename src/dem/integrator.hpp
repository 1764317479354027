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

// The flow u_x = rate z + speed against which particle displacements are
// tracked for the rebuild test. Any such flow gives a valid test: through it
// a pair within the cutoff separates by at most |rate| cutoff per unit time
// (the affine bound) on top of the two displacements. The closer it is to the
// particles' own motion, the rarer the rebuilds: simple shear uses its
// streaming profile, a chute the least-squares line through its velocities.
struct ReferenceFlow {
    double rate = 0.0, speed = 0.0;
};

// The least-squares line u_x = rate z + speed through the velocities of the
// particles that move (frozen ones are at rest in any case); zero for fewer
// than two of them or no spread in z.
ReferenceFlow fittedReferenceFlow(const Particles& particles);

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

// Thread `self` kicks the owners of its pairs, ranges[self]. The forces on
// them are in its buffer and, where they lie in the partner bands of other
// threads' ranges (partnerBands), in those threads' buffers: collectForces
// adds the latter into buffer `self`. It leaves the sources as they are
// (each pair loop clears its own buffer where it adds) unless `clearSources`:
// a run of steps ends with a collect whose forces stay for the next run's
// first kick, which collects again.
void collectForces(ForceBuffers& buffers, const NeighbourList& list, int self,
                   const std::vector<OwnerRange>& ranges, bool clearSources);

// `units` are those of the forces in the buffers. `acceleration` is a
// uniform body acceleration (gravity) added to every mobile particle;
// frozen particles (Particles::frozen) are not moved. Without either (simple
// shear) the passes are the plain ones, bit for bit.
//
// After collectForces: the second half-kick of the last step (if
// `finishStep`) and the first of the next as one, and the drift, then clears
// buffer `self` over [begin, end) for the next force evaluation. No wrapping:
// that waits for the next rebuild. Accumulates each particle's displacement
// relative to the reference flow.
KickSummary kickDrift(Particles& particles, ForceBuffers& buffers, FixedPointScale units,
                      ReferenceFlow flow, Vec3 acceleration, int self, double dt, std::size_t begin,
                      std::size_t end, bool finishStep);

// After collectForces: the second half-kick only (velocities at full step,
// for measurements); the forces stay in buffer `self` for the next kickDrift.
void kick(Particles& particles, const ForceBuffers& buffers, FixedPointScale units, Vec3 acceleration,
          int self, double dt, std::size_t begin, std::size_t end);

// True when the passes must add a body acceleration or skip frozen particles.
inline bool hasBodyTerms(const Particles& particles, Vec3 acceleration)
{
    return particles.frozen > 0 || acceleration.x != 0.0 || acceleration.y != 0.0 || acceleration.z != 0.0;
}

} // namespace dem
