#pragma once
// Touching pairs collected across owners into one structure-of-arrays batch,
// so the contact law runs as a plain loop over arrays that the compiler
// vectorises (square roots, divisions and the Coulomb cap of 4-8 contacts at
// a time), including the conversion of forces to fixed point. Gathering
// particle data into the batch and scattering forces back are separate scalar
// loops.
#include "contactLaw.hpp"
#include "fixedPoint.hpp"

#include <cstdint>

namespace dem {

// Cache-line aligned: each thread fills its own batch all the time.
struct alignas(64) ContactBatch {
    static constexpr std::uint32_t capacity = 128;
    std::uint32_t count = 0;
    std::uint32_t pair[capacity], owner[capacity], other[capacity];
    double rx[capacity], ry[capacity], rz[capacity], r2[capacity];     // r_i - r_j
    double dvx[capacity], dvy[capacity], dvz[capacity];                // v_i - v_j
    double wx[capacity], wy[capacity], wz[capacity];                   // w_i + w_j
    double ux[capacity], uy[capacity], uz[capacity];                   // spring u_t
    std::int64_t qfx[capacity], qfy[capacity], qfz[capacity];        // force on i, fixed point
    std::int64_t qtx[capacity], qty[capacity], qtz[capacity];        // torque on i and j, fixed point
    double fx[capacity], fy[capacity], fz[capacity], overlap[capacity]; // when measuring
};

// Evaluates the contact law for every pair of the batch (in place: the
// springs are updated, forces and torques filled in, also in units 1/scale).
// Forces in double precision and overlaps only when `measure`d (stress).
template <ContactModel model, bool measure>
inline void evaluateBatch(const ContactParameters& p, ContactBatch& b, double dt, FixedPointScale scale)
{
    const std::uint32_t m = b.count;
    for (std::uint32_t q = 0; q < m; ++q) {
        const ContactGeometry g = contactGeometry(p, {b.rx[q], b.ry[q], b.rz[q]}, b.r2[q]);
        Vec3 u{b.ux[q], b.uy[q], b.uz[q]};
        const TrialForce t =
            trialForce<model>(p, g, {b.dvx[q], b.dvy[q], b.dvz[q]}, {b.wx[q], b.wy[q], b.wz[q]}, u, dt);
        const ContactForce c = coulombLimit(p, g, t, u);
        b.ux[q] = u.x;
        b.uy[q] = u.y;
        b.uz[q] = u.z;
        if constexpr (measure) {
            b.fx[q] = c.force.x;
            b.fy[q] = c.force.y;
            b.fz[q] = c.force.z;
            b.overlap[q] = c.overlap;
        }
        b.qfx[q] = toFixed(c.force.x, scale.force);
        b.qfy[q] = toFixed(c.force.y, scale.force);
        b.qfz[q] = toFixed(c.force.z, scale.force);
        b.qtx[q] = toFixed(c.torque.x, scale.torque);
        b.qty[q] = toFixed(c.torque.y, scale.torque);
        b.qtz[q] = toFixed(c.torque.z, scale.torque);
    }
}

} // namespace dem
