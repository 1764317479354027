#include "forces.hpp"

#include <algorithm>

namespace dem {

namespace {

// Pairs of one owner are handled in chunks: a first, branch-free pass finds
// the touching pairs (about 40 % of the list; an unpredictable test per pair
// would cost a mispredicted branch each) and clears the springs of the others;
// then the contact law runs stage by stage over the touching pairs.
constexpr std::uint32_t chunk = 32;

// The measuring variant is a separate instantiation so the common step pays
// nothing for the stress bookkeeping.
template <ContactModel model, bool measure>
void pairLoop(const Particles& particles, NeighbourList& list, const LeesEdwardsBox& box,
              const ContactParameters& contact, double dt, Vec3* force, Vec3* torque,
              std::uint32_t ownerBegin, std::uint32_t ownerEnd, ContactSums* sums)
{
    const Vec3* pos = particles.position.data();
    const Vec3* vel = particles.velocity.data();
    const Vec3* spin = particles.omega.data();
    const std::uint32_t* start = list.start.data();
    const std::uint32_t* partner = list.partner.data();
    const std::uint8_t* image = list.image.data();
    Vec3* history = list.history.data();
    const double contact2 = contact.diameter * contact.diameter;
    const ImageTable images = imageTable(box);

    std::uint32_t touching[chunk];
    Vec3 separations[chunk];
    double distances2[chunk];
    ContactGeometry geometry[chunk];
    TrialForce trial[chunk];

    for (std::uint32_t i = ownerBegin; i < ownerEnd; ++i) {
        const Vec3 ri = pos[i];
        const Vec3 vi = vel[i];
        const Vec3 wi = spin[i];
        Vec3 fi{0, 0, 0};
        Vec3 ti{0, 0, 0};
        for (std::uint32_t k0 = start[i]; k0 < start[i + 1]; k0 += chunk) {
            const std::uint32_t k1 = std::min(k0 + chunk, start[i + 1]);
            std::uint32_t m = 0;
            for (std::uint32_t k = k0; k < k1; ++k) {
                const Vec3 r = ri - pos[partner[k]] - images.shift[image[k]];
                const double r2 = norm2(r);
                const bool touch = r2 < contact2;
                touching[m] = k;
                separations[m] = r;
                distances2[m] = r2;
                m += touch;
                // Separated pairs forget their spring (history starts anew at
                // the next touch, as in LAMMPS' gran/*/history).
                const double keep = touch ? 1.0 : 0.0;
                history[k] = keep * history[k];
            }
            for (std::uint32_t q = 0; q < m; ++q)
                geometry[q] = contactGeometry(contact, separations[q], distances2[q]);
            for (std::uint32_t q = 0; q < m; ++q) {
                const std::uint32_t k = touching[q];
                const std::uint32_t j = partner[k];
                Vec3 dv = vi - vel[j];
                dv.x -= images.velocityShift[image[k]];
                trial[q] = trialForce<model>(contact, geometry[q], dv, wi + spin[j], history[k], dt);
            }
            for (std::uint32_t q = 0; q < m; ++q) {
                const std::uint32_t k = touching[q];
                const std::uint32_t j = partner[k];
                const ContactForce c = coulombLimit(contact, geometry[q], trial[q], history[k]);
                fi += c.force;
                ti += c.torque;
                force[j] -= c.force;
                torque[j] += c.torque;
                if constexpr (measure) {
                    sums->virial.addOuter(separations[q], c.force);
                    ++sums->contacts;
                    sums->overlapSum += c.overlap;
                    sums->overlapMax = std::max(sums->overlapMax, c.overlap);
                }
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
    // The buffers arrive zeroed: the integrator clears each entry right after
    // its last read, saving a separate pass over memory.
    std::vector<Vec3>& f = buffers.force[thread];
    std::vector<Vec3>& t = buffers.torque[thread];
    const std::uint32_t begin = list.ownerSplit[thread];
    const std::uint32_t end = list.ownerSplit[thread + 1];
    const bool hertz = contact.model == ContactModel::hertz;
    if (sums && hertz)
        pairLoop<ContactModel::hertz, true>(particles, list, box, contact, dt, f.data(), t.data(), begin, end, sums);
    else if (sums)
        pairLoop<ContactModel::hooke, true>(particles, list, box, contact, dt, f.data(), t.data(), begin, end, sums);
    else if (hertz)
        pairLoop<ContactModel::hertz, false>(particles, list, box, contact, dt, f.data(), t.data(), begin, end, nullptr);
    else
        pairLoop<ContactModel::hooke, false>(particles, list, box, contact, dt, f.data(), t.data(), begin, end, nullptr);
}

} // namespace dem
