#include "integrator.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace dem {

namespace {

// Lines of boundary particles are read by another thread's pair loop, so a
// store to them waits until that core gives them up. Requesting them for
// writing a few lines ahead overlaps those transfers instead of stalling on
// each in turn. Pointless (and skipped) with one thread.
constexpr std::size_t ahead = 24; // elements, ~9 cache lines of Vec3

inline void prefetchForWrite(bool shared, std::initializer_list<const Vec3*> arrays, std::size_t i,
                             std::size_t end)
{
#if defined(__GNUC__)
    if (shared && i + ahead < end)
        for (const Vec3* a : arrays) __builtin_prefetch(a + i + ahead, 1);
#else
    (void)shared, (void)arrays, (void)i, (void)end;
#endif
}

} // namespace

void collectForces(ForceBuffers& buffers, const NeighbourList& list, int self,
                   const std::vector<OwnerRange>& ranges, bool clearSources)
{
    FixedVec3* __restrict f = buffers.force[self].data();
    FixedVec3* __restrict t = buffers.torque[self].data();
    const std::size_t n = buffers.force[self].size();
    const OwnerRange mine = ranges[self];
    for (std::size_t other = 0; other < ranges.size(); ++other) {
        if (other == static_cast<std::size_t>(self)) continue;
        FixedVec3* __restrict fo = buffers.force[other].data();
        FixedVec3* __restrict to = buffers.torque[other].data();
        for (IndexInterval band : partnerBands(list, n, ranges[other].begin, ranges[other].end).band) {
            const std::size_t end = std::min(band.end, mine.end);
            for (std::size_t i = std::max(band.begin, mine.begin); i < end; ++i) {
                f[i] += fo[i];
                t[i] += to[i];
                if (clearSources) {
                    fo[i] = FixedVec3{0, 0, 0};
                    to[i] = FixedVec3{0, 0, 0};
                }
            }
        }
    }
}

namespace {

// The update loops, with or without body terms (frozen particles, a body
// acceleration); the plain loop is the simple-shear one, unchanged.
// The half-kick(s) of one particle. With `body` a frozen particle keeps its
// (zero) velocity through a factor 0, branch-free since frozen and mobile
// particles are interleaved in the cell order, and the body acceleration is
// added; without, the plain velocity Verlet update.
template <bool body>
inline void kickParticle(Vec3& v, Vec3& w, const FixedVec3& f, const FixedVec3& t, double kv, double kw,
                         Vec3 dvBody, bool mobile)
{
    if constexpr (body) {
        const double factor = mobile ? 1.0 : 0.0;
        v += factor * (fromFixed(f, kv) + dvBody);
        w += factor * fromFixed(t, kw);
    } else {
        v += fromFixed(f, kv);
        w += fromFixed(t, kw);
    }
}

template <bool body>
KickSummary kickDriftLoop(Particles& particles, ForceBuffers& buffers, FixedPointScale units, ReferenceFlow flow,
                   Vec3 acceleration, int self, double dt, std::size_t begin, std::size_t end, double halves)
{
    // Both half-kicks in one multiplication; the fixed-point unit is folded
    // into the factors (exact: a power of two).
    const double kv = halves * dt / particles.mass / units.force;
    const double kw = halves * dt / particles.inertia / units.torque;
    const Vec3 dvBody = (halves * dt) * acceleration;
    const double rate = flow.rate, speed = flow.speed;
    const bool shared = buffers.force.size() > 1;
    // Distinct arrays (restrict). The largest displacements and speeds are
    // found in the same pass: a second one would read d and v again.
    FixedVec3* __restrict f = buffers.force[self].data();
    FixedVec3* __restrict t = buffers.torque[self].data();
    Vec3* __restrict x = particles.position.data();
    Vec3* __restrict v = particles.velocity.data();
    Vec3* __restrict w = particles.omega.data();
    Vec3* __restrict d = particles.displacement.data();
    const std::uint32_t* __restrict id = particles.id.data();
    const std::uint32_t frozen = particles.frozen;
    KickSummary out; // displacements as squared lengths
    for (std::size_t i = begin; i < end; ++i) {
        prefetchForWrite(shared, {x, v, w}, i, end);
        kickParticle<body>(v[i], w[i], f[i], t[i], kv, kw, dvBody, body && id[i] >= frozen);
        f[i] = FixedVec3{0, 0, 0}; // ready for the next force evaluation
        t[i] = FixedVec3{0, 0, 0};
        const Vec3 vi = v[i];
        const Vec3 di = d[i] + dt * Vec3{vi.x - rate * x[i].z - speed, vi.y, vi.z};
        d[i] = di;
        x[i] += dt * vi;
        out.displacement.add(norm2(di));
        out.maxSpeed2 = maxKeepingNaN(out.maxSpeed2, norm2(vi));
    }
    return out;
}

template <bool body>
void kickLoop(Particles& particles, const ForceBuffers& buffers, FixedPointScale units, Vec3 acceleration,
              int self, double dt, std::size_t begin, std::size_t end)
{
    const double kv = 0.5 * dt / particles.mass / units.force;
    const double kw = 0.5 * dt / particles.inertia / units.torque;
    const Vec3 dvBody = (0.5 * dt) * acceleration;
    const bool shared = buffers.force.size() > 1;
    const FixedVec3* f = buffers.force[self].data();
    const FixedVec3* t = buffers.torque[self].data();
    Vec3* v = particles.velocity.data();
    Vec3* w = particles.omega.data();
    const std::uint32_t* id = particles.id.data();
    const std::uint32_t frozen = particles.frozen;
    for (std::size_t i = begin; i < end; ++i) {
        prefetchForWrite(shared, {v, w}, i, end);
        kickParticle<body>(v[i], w[i], f[i], t[i], kv, kw, dvBody, body && id[i] >= frozen);
    }
}

} // namespace

ReferenceFlow fittedReferenceFlow(const Particles& particles)
{
    double n = 0.0, z = 0.0, u = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (particles.isFrozen(i)) continue;
        n += 1.0;
        z += particles.position[i].z;
        u += particles.velocity[i].x;
    }
    if (n < 2.0) return {};
    z /= n;
    u /= n;
    double zz = 0.0, zu = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (particles.isFrozen(i)) continue;
        const double dz = particles.position[i].z - z;
        zz += dz * dz;
        zu += dz * (particles.velocity[i].x - u);
    }
    const double rate = zz > 0.0 ? zu / zz : 0.0;
    if (!std::isfinite(rate) || !std::isfinite(u)) return {}; // a blown-up run is caught by its speeds
    return {rate, u - rate * z};
}

KickSummary kickDrift(Particles& particles, ForceBuffers& buffers, FixedPointScale units,
                      ReferenceFlow flow, Vec3 acceleration, int self, double dt, std::size_t begin,
                      std::size_t end, bool finishStep)
{
    const double halves = finishStep ? 1.0 : 0.5;
    KickSummary out =
        hasBodyTerms(particles, acceleration)
            ? kickDriftLoop<true>(particles, buffers, units, flow, acceleration, self, dt, begin, end, halves)
            : kickDriftLoop<false>(particles, buffers, units, flow, acceleration, self, dt, begin, end, halves);
    out.displacement.first = std::sqrt(out.displacement.first);
    out.displacement.second = std::sqrt(out.displacement.second);
    return out;
}

void kick(Particles& particles, const ForceBuffers& buffers, FixedPointScale units, Vec3 acceleration,
          int self, double dt, std::size_t begin, std::size_t end)
{
    if (hasBodyTerms(particles, acceleration))
        kickLoop<true>(particles, buffers, units, acceleration, self, dt, begin, end);
    else
        kickLoop<false>(particles, buffers, units, acceleration, self, dt, begin, end);
}

} // namespace dem
