#include "integrator.hpp"

#include <algorithm>

namespace dem {

TopTwo kickDrift(Particles& particles, ForceBuffers& buffers, const LeesEdwardsBox& box,
                 double dt, std::size_t begin, std::size_t end)
{
    const double kv = 0.5 * dt / particles.mass;
    const double kw = 0.5 * dt / particles.inertia;
    const double rate = box.shearRate;
    // Distinct arrays (restrict) and no reduction in the update loop; the
    // largest displacements are found in a second, cheap pass.
    Vec3* __restrict f = buffers.force[0].data();
    Vec3* __restrict t = buffers.torque[0].data();
    Vec3* __restrict x = particles.position.data();
    Vec3* __restrict v = particles.velocity.data();
    Vec3* __restrict w = particles.omega.data();
    Vec3* __restrict d = particles.displacement.data();
    for (std::size_t i = begin; i < end; ++i) {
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

void reduceForces(ForceBuffers& buffers, std::size_t begin, std::size_t end)
{
    const std::size_t nThreads = buffers.force.size();
    for (std::size_t b = 1; b < nThreads; ++b) {
        Vec3* fb = buffers.force[b].data();
        Vec3* tb = buffers.torque[b].data();
        Vec3* f = buffers.force[0].data();
        Vec3* t = buffers.torque[0].data();
        for (std::size_t i = begin; i < end; ++i) {
            f[i] += fb[i];
            t[i] += tb[i];
            fb[i] = Vec3{0, 0, 0}; // ready for the next force evaluation
            tb[i] = Vec3{0, 0, 0};
        }
    }
}

void reduceAndKick(Particles& particles, ForceBuffers& buffers, double dt,
                   std::size_t begin, std::size_t end)
{
    reduceForces(buffers, begin, end);
    const double kv = 0.5 * dt / particles.mass;
    const double kw = 0.5 * dt / particles.inertia;
    const Vec3* f = buffers.force[0].data();
    const Vec3* t = buffers.torque[0].data();
    Vec3* v = particles.velocity.data();
    Vec3* w = particles.omega.data();
    for (std::size_t i = begin; i < end; ++i) {
        v[i] += kv * f[i];
        w[i] += kw * t[i];
    }
}

} // namespace dem
