#include "forces.hpp"

#include <algorithm>

namespace dem {

namespace {

// The measuring variant is a separate instantiation so the common step pays
// nothing for the stress bookkeeping.
template <bool measure>
void pairLoop(const Particles& particles, NeighbourList& list, const LeesEdwardsBox& box,
              const ContactParameters& contact, double dt, Vec3* force, Vec3* torque,
              std::uint32_t ownerBegin, std::uint32_t ownerEnd, ContactSums* sums)
{
    const Vec3* pos = particles.position.data();
    const Vec3* vel = particles.velocity.data();
    const Vec3* spin = particles.omega.data();
    const std::uint32_t* start = list.start.data();
    const std::uint32_t* partner = list.partner.data();
    Vec3* history = list.history.data();
    const double contact2 = contact.diameter * contact.diameter;

    for (std::uint32_t i = ownerBegin; i < ownerEnd; ++i) {
        const Vec3 ri = pos[i];
        Vec3 fi{0, 0, 0};
        Vec3 ti{0, 0, 0};
        for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
            const std::uint32_t j = partner[k];
            int image;
            const Vec3 r = separation(box, ri, pos[j], image);
            const double r2 = norm2(r);
            if (r2 >= contact2) {
                // Separated pairs forget their spring (history starts anew
                // at the next touch, as in LAMMPS' gran/*/history).
                history[k] = Vec3{0, 0, 0};
                continue;
            }
            const double dist = std::sqrt(r2);
            const Vec3 dv = relativeVelocity(box, vel[i], vel[j], image);
            const ContactForce c =
                contactForce(contact, r, dist, dv, spin[i] + spin[j], history[k], dt);
            fi += c.force;
            ti += c.torque;
            force[j] -= c.force;
            torque[j] += c.torque;
            if constexpr (measure) {
                sums->virial.addOuter(r, c.force);
                ++sums->contacts;
                sums->overlapSum += c.overlap;
                sums->overlapMax = std::max(sums->overlapMax, c.overlap);
            }
        }
        force[i] += fi;
        torque[i] += ti;
    }
}

} // namespace

void computePairForces(const Particles& particles, NeighbourList& list,
                       const LeesEdwardsBox& box, const ContactParameters& contact,
                       double dt, ForceBuffers& buffers, int thread, ContactSums* sums)
{
    std::vector<Vec3>& f = buffers.force[thread];
    std::vector<Vec3>& t = buffers.torque[thread];
    std::fill(f.begin(), f.end(), Vec3{0, 0, 0});
    std::fill(t.begin(), t.end(), Vec3{0, 0, 0});
    const std::uint32_t begin = list.ownerSplit[thread];
    const std::uint32_t end = list.ownerSplit[thread + 1];
    if (sums)
        pairLoop<true>(particles, list, box, contact, dt, f.data(), t.data(), begin, end, sums);
    else
        pairLoop<false>(particles, list, box, contact, dt, f.data(), t.data(), begin, end, nullptr);
}

} // namespace dem
