#include "forces.hpp"

#include <algorithm>

namespace dem {

namespace {

// The list is scanned owner by owner in chunks of a row: a branch-free pass
// finds the touching pairs (about 40 % of the list; an unpredictable test per
// pair would cost a mispredicted branch each), clears the springs of the
// others and appends the touching ones to a batch; full batches go through
// gather -> contact law (vectorised) -> scatter.
constexpr std::uint32_t rowChunk = 32;
static_assert(ContactBatch::capacity >= 2 * rowChunk, "a chunk must fit after a flush check");

struct PairData {
    const Vec3* pos;
    const Vec3* vel;
    const Vec3* spin;
    const std::uint32_t* partner;
    const std::uint8_t* image;
    Vec3* history;
    std::uint8_t* springSet;
    Vec3* force;
    Vec3* torque;
    ImageTable images;
};

void gather(const PairData& d, ContactBatch& b)
{
    for (std::uint32_t q = 0; q < b.count; ++q) {
        const std::uint32_t i = b.owner[q], j = b.other[q], k = b.pair[q];
        const Vec3 r = d.pos[i] - d.pos[j] - d.images.shift[d.image[k]];
        b.rx[q] = r.x;
        b.ry[q] = r.y;
        b.rz[q] = r.z;
        b.r2[q] = norm2(r);
        const Vec3 vi = d.vel[i], vj = d.vel[j], wi = d.spin[i], wj = d.spin[j], u = d.history[k];
        b.dvx[q] = vi.x - vj.x - d.images.velocityShift[d.image[k]];
        b.dvy[q] = vi.y - vj.y;
        b.dvz[q] = vi.z - vj.z;
        b.wx[q] = wi.x + wj.x;
        b.wy[q] = wi.y + wj.y;
        b.wz[q] = wi.z + wj.z;
        b.ux[q] = u.x;
        b.uy[q] = u.y;
        b.uz[q] = u.z;
    }
}

template <bool measure>
void scatter(const PairData& d, const ContactBatch& b, ContactSums* sums)
{
    for (std::uint32_t q = 0; q < b.count; ++q) {
        const std::uint32_t i = b.owner[q], j = b.other[q];
        const Vec3 f{b.fx[q], b.fy[q], b.fz[q]};
        const Vec3 t{b.tx[q], b.ty[q], b.tz[q]};
        d.history[b.pair[q]] = Vec3{b.ux[q], b.uy[q], b.uz[q]};
        d.force[i] += f;
        d.force[j] -= f;
        d.torque[i] += t;
        d.torque[j] += t;
        if constexpr (measure) {
            sums->virial.addOuter({b.rx[q], b.ry[q], b.rz[q]}, f);
            sums->overlapSum += b.overlap[q];
            sums->overlapMax = std::max(sums->overlapMax, b.overlap[q]);
        }
    }
    if constexpr (measure) sums->contacts += b.count;
}

// The measuring variant is a separate instantiation so the common step pays
// nothing for the stress bookkeeping.
template <ContactModel model, bool measure>
void pairLoop(const Particles& particles, NeighbourList& list, const LeesEdwardsBox& box,
              const ContactParameters& contact, double dt, Vec3* force, Vec3* torque,
              std::uint32_t ownerBegin, std::uint32_t ownerEnd, ContactBatch& batch, ContactSums* sums)
{
    const PairData d{particles.position.data(), particles.velocity.data(), particles.omega.data(),
                     list.partner.data(), list.image.data(), list.history.data(), list.springSet.data(),
                     force, torque,
                     imageTable(box)};
    const std::uint32_t* start = list.start.data();
    const double contact2 = contact.diameter * contact.diameter;
    const auto flush = [&] {
        gather(d, batch);
        evaluateBatch<model>(contact, batch, dt);
        scatter<measure>(d, batch, sums);
        batch.count = 0;
    };

    batch.count = 0;
    for (std::uint32_t i = ownerBegin; i < ownerEnd; ++i) {
        const Vec3 ri = d.pos[i];
        for (std::uint32_t k0 = start[i]; k0 < start[i + 1]; k0 += rowChunk) {
            const std::uint32_t k1 = std::min(k0 + rowChunk, start[i + 1]);
            std::uint32_t m = batch.count;
            for (std::uint32_t k = k0; k < k1; ++k) {
                const std::uint32_t j = d.partner[k];
                const Vec3 r = ri - d.pos[j] - d.images.shift[d.image[k]];
                const double r2 = norm2(r);
                const bool touch = r2 < contact2;
                // Only indices are kept (r is recomputed for the touching
                // pairs in gather): four fewer stores for every listed pair.
                batch.pair[m] = k;
                batch.owner[m] = i;
                batch.other[m] = j;
                m += touch;
                // Separated pairs forget their spring (history starts anew at
                // the next touch, as in LAMMPS' gran/*/history). Contacts
                // last many steps, so this branch is rarely taken.
                if (d.springSet[k] != touch) {
                    if (!touch) d.history[k] = Vec3{0, 0, 0};
                    d.springSet[k] = touch;
                }
            }
            batch.count = m;
            if (batch.count > ContactBatch::capacity - rowChunk) flush();
        }
    }
    if (batch.count > 0) flush();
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
    ContactBatch& batch = buffers.batch[thread];
    const bool hertz = contact.model == ContactModel::hertz;
    if (sums && hertz)
        pairLoop<ContactModel::hertz, true>(particles, list, box, contact, dt, f.data(), t.data(), begin, end, batch, sums);
    else if (sums)
        pairLoop<ContactModel::hooke, true>(particles, list, box, contact, dt, f.data(), t.data(), begin, end, batch, sums);
    else if (hertz)
        pairLoop<ContactModel::hertz, false>(particles, list, box, contact, dt, f.data(), t.data(), begin, end, batch, nullptr);
    else
        pairLoop<ContactModel::hooke, false>(particles, list, box, contact, dt, f.data(), t.data(), begin, end, batch, nullptr);
}

} // namespace dem
