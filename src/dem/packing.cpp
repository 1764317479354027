#include "packing.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dem {

std::uint64_t Random::next()
{
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

double cubicBoxLength(std::size_t n, double diameter, double phi)
{
    const double vParticle = 3.14159265358979323846 * diameter * diameter * diameter / 6.0;
    return std::cbrt(static_cast<double>(n) * vParticle / phi);
}

void randomLoosePacking(Particles& particles, LeesEdwardsBox& box, std::size_t n, double phi,
                        std::uint64_t seed)
{
    const double d = particles.diameter;
    const double L = cubicBoxLength(n, d, phi);
    box.length = {L, L, L};
    box.shearRate = 0.0;
    box.offset = 0.0;
    particles.resize(n);
    Random rng(seed);
    const std::size_t maxAttempts = 1000 * n + 100000;
    std::size_t placed = 0, attempts = 0;
    while (placed < n) {
        if (++attempts > maxAttempts)
            throw std::runtime_error("random packing stalled after " + std::to_string(placed) +
                                     " of " + std::to_string(n) + " particles");
        const Vec3 r{rng.uniform() * L, rng.uniform() * L, rng.uniform() * L};
        bool free = true;
        for (std::size_t j = 0; j < placed && free; ++j) {
            int image;
            free = norm2(separation(box, r, particles.position[j], image)) >= d * d;
        }
        if (free) particles.position[placed++] = r;
    }
}

void compressToVolumeFraction(Simulation& sim, const CompressionSettings& settings,
                              const std::function<void(double)>& progress)
{
    const double mu = sim.contact.mu;
    sim.contact.mu = 0.0;
    sim.box.shearRate = 0.0;
    sim.box.offset = 0.0;
    const double d = sim.particles.diameter;
    const double phi0 = static_cast<double>(sim.particles.size()) * 3.14159265358979323846 * d * d * d /
                        6.0 / sim.box.volume();
    refreshForces(sim);
    const std::uint64_t total = settings.compressionSteps + settings.relaxSteps;
    double phiNow = phi0;
    const auto stopped = [&] { return settings.stop && settings.stop->load(std::memory_order_relaxed); };
    for (std::uint64_t k = 1; k <= settings.compressionSteps && !stopped(); ++k) {
        const double phiNext = phi0 + (settings.phi - phi0) * static_cast<double>(k) /
                                          static_cast<double>(settings.compressionSteps);
        const double s = std::cbrt(phiNow / phiNext);
        sim.box.length = s * sim.box.length;
        for (Vec3& r : sim.particles.position) r = s * r;
        // Pairs just outside the list may come closer by at most (1/s - 1) cutoff.
        sim.list.affine += (1.0 / s - 1.0) * sim.list.cutoff;
        phiNow = phiNext;
        step(sim);
        if (progress && k % 1000 == 0) progress(static_cast<double>(k) / total);
    }
    for (std::uint64_t k = 1; k <= settings.relaxSteps && !stopped(); ++k) {
        step(sim);
        if (progress && k % 1000 == 0)
            progress(static_cast<double>(settings.compressionSteps + k) / total);
    }
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        sim.particles.velocity[i] = Vec3{0, 0, 0};
        sim.particles.omega[i] = Vec3{0, 0, 0};
    }
    for (Vec3& h : sim.list.history) h = Vec3{0, 0, 0};
    sim.contact.mu = mu;
    refreshForces(sim);
}

} // namespace dem
