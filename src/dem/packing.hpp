#pragma once
// Start-up protocol: random non-overlapping spheres at a low volume fraction,
// then a slow affine compression of the box to the target volume fraction with
// friction switched off (so the packing can reach phi above the frictional
// jamming point without locking up), a relaxation at fixed volume, and finally
// all velocities set to zero. The shear start (linear profile) follows in
// startShear().
#include "simulation.hpp"

#include <atomic>
#include <cstdint>
#include <functional>

namespace dem {

// Deterministic, portable random numbers (splitmix64): the same seed gives the
// same packing on every platform and standard library.
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next();
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; } // [0, 1)

private:
    std::uint64_t state_;
};

// Cubic box holding n spheres of the particles' diameter at volume fraction phi.
double cubicBoxLength(std::size_t n, double diameter, double phi);

// Random sequential insertion into a cubic box at volume fraction phi (must be
// well below the RSA limit ~0.38). Throws if insertion stalls.
void randomLoosePacking(Particles& particles, LeesEdwardsBox& box, std::size_t n, double phi,
                        std::uint64_t seed);

struct CompressionSettings {
    double phi = 0.58;
    std::uint64_t compressionSteps = 20000;
    std::uint64_t relaxSteps = 5000;
    // Polled every step; once set, compression and relaxation stop where
    // they are (the packing is then left at a lower phi).
    const std::atomic<bool>* stop = nullptr;
};

// Compresses (see above). `progress` (may be empty) gets the fraction done.
void compressToVolumeFraction(Simulation& sim, const CompressionSettings& settings,
                              const std::function<void(double)>& progress = {});

} // namespace dem
