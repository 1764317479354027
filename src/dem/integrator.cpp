#include "integrator.hpp"

#include <algorithm>
#include <initializer_list>

namespace dem {

namespace {

// Lines of boundary particles are read by a lower thread's pair loop, so a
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

TopTwo kickDrift(Particles& particles, ForceBuffers& buffers, const LeesEdwardsBox& box, int self,
                 double dt, std::size_t begin, std::size_t end)
{
    const double kv = 0.5 * dt / particles.mass;
    const double kw = 0.5 * dt / particles.inertia;
    const double rate = box.shearRate;
    const bool shared = buffers.force.size() > 1;
    // Distinct arrays (restrict) and no reduction in the update loop; the
    // largest displacements are found in a second, cheap pass.
    Vec3* __restrict f = buffers.force[self].data();
    Vec3* __restrict t = buffers.torque[self].data();
    Vec3* __restrict x = particles.position.data();
    Vec3* __restrict v = particles.velocity.data();
    Vec3* __restrict w = particles.omega.data();
    Vec3* __restrict d = particles.displacement.data();
    for (std::size_t i = begin; i < end; ++i) {
        prefetchForWrite(shared, {x, v, w}, i, end);
        v[i] += kv * f[i];
        w[i] += kw * t[i];
        f[i] = Vec3{0, 0, 0}; // ready for the next force evaluation
        t[i] = Vec3{0, 0, 0};
        // Displacement relative to the streaming flow u_x = rate * z.
        d[i] += dt * Vec3{v[i].x - rate * x[i].z, v[i].y, v[i].z};
        x[i] += dt * v[i];
    }
    TopTwo top; // of squared lengths, then square-rooted
    for (std::size_t i = begin; i < end; ++i) top.add(norm2(d[i]));
    top.first = std::sqrt(top.first);
    top.second = std::sqrt(top.second);
    return top;
}

void addGhostForces(ForceBuffers& buffers, const NeighbourList& list, int self, std::size_t begin,
                    std::size_t end)
{
    Vec3* f = buffers.force[self].data();
    Vec3* t = buffers.torque[self].data();
    for (int lower = 0; lower < self; ++lower) {
        const std::vector<std::uint32_t>& ghosts = list.ghosts[lower];
        const Vec3* fl = buffers.force[lower].data();
        const Vec3* tl = buffers.torque[lower].data();
        auto g = std::lower_bound(ghosts.begin(), ghosts.end(), begin);
        const auto last = std::lower_bound(g, ghosts.end(), end);
        for (; g != last; ++g) {
            f[*g] += fl[*g];
            t[*g] += tl[*g];
        }
    }
}

void clearGhostForces(ForceBuffers& buffers, const NeighbourList& list, int self)
{
    if (static_cast<std::size_t>(self) >= list.ghosts.size()) return;
    Vec3* f = buffers.force[self].data();
    Vec3* t = buffers.torque[self].data();
    for (std::uint32_t g : list.ghosts[self]) {
        f[g] = Vec3{0, 0, 0};
        t[g] = Vec3{0, 0, 0};
    }
}

void reduceAndKick(Particles& particles, ForceBuffers& buffers, const NeighbourList& list, int self,
                   double dt, std::size_t begin, std::size_t end)
{
    addGhostForces(buffers, list, self, begin, end);
    const double kv = 0.5 * dt / particles.mass;
    const double kw = 0.5 * dt / particles.inertia;
    const bool shared = buffers.force.size() > 1;
    const Vec3* f = buffers.force[self].data();
    const Vec3* t = buffers.torque[self].data();
    Vec3* v = particles.velocity.data();
    Vec3* w = particles.omega.data();
    for (std::size_t i = begin; i < end; ++i) {
        prefetchForWrite(shared, {v, w}, i, end);
        v[i] += kv * f[i];
        w[i] += kw * t[i];
    }
}

} // namespace dem
