#include "integrator.hpp"

#include <algorithm>

namespace dem {

double kickDrift(Particles& particles, ForceBuffers& buffers, const LeesEdwardsBox& box,
                 double dt, std::size_t begin, std::size_t end)
{
    const double kv = 0.5 * dt / particles.mass;
    const double kw = 0.5 * dt / particles.inertia;
    Vec3* f = buffers.force[0].data();
    Vec3* t = buffers.torque[0].data();
    Vec3* x = particles.position.data();
    Vec3* v = particles.velocity.data();
    Vec3* w = particles.omega.data();
    Vec3* d = particles.displacement.data();
    double max2 = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
        v[i] += kv * f[i];
        w[i] += kw * t[i];
        f[i] = Vec3{0, 0, 0}; // ready for the next force evaluation
        t[i] = Vec3{0, 0, 0};
        d[i] += dt * (v[i] - streamingVelocity(box, x[i].z));
        max2 = std::max(max2, norm2(d[i]));
        x[i] += dt * v[i];
    }
    return std::sqrt(max2);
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
