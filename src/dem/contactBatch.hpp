#pragma once
// Touching pairs collected across owners into one structure-of-arrays batch,
// so the contact law runs as a plain loop over arrays that the compiler
// vectorises (square roots, divisions and the Coulomb cap of 4-8 contacts at
// a time). Gathering particle data into the batch and scattering forces back
// are separate scalar loops.
#include "contactLaw.hpp"

#include <cstdint>

namespace dem {

struct ContactBatch {
    static constexpr std::uint32_t capacity = 128;
    std::uint32_t count = 0;
    std::uint32_t pair[capacity], owner[capacity], other[capacity];
    double rx[capacity], ry[capacity], rz[capacity], r2[capacity];     // r_i - r_j
    double dvx[capacity], dvy[capacity], dvz[capacity];                // v_i - v_j
    double wx[capacity], wy[capacity], wz[capacity];                   // w_i + w_j
    double ux[capacity], uy[capacity], uz[capacity];                   // spring u_t
    double fx[capacity], fy[capacity], fz[capacity];                   // force on i
    double tx[capacity], ty[capacity], tz[capacity];                   // torque on i and j
    double overlap[capacity];
};

// Evaluates the contact law for every pair of the batch (in place: the
// springs are updated, forces and torques filled in).
template <ContactModel model>
inline void evaluateBatch(const ContactParameters& p, ContactBatch& b, double dt)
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
        b.fx[q] = c.force.x;
        b.fy[q] = c.force.y;
        b.fz[q] = c.force.z;
        b.tx[q] = c.torque.x;
        b.ty[q] = c.torque.y;
        b.tz[q] = c.torque.z;
        b.overlap[q] = c.overlap;
    }
}

} // namespace dem
