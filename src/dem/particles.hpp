#pragma once
// Hot per-particle data as a structure of arrays: each field is one
// contiguous array so the integrator streams through memory and the pair loop
// touches only what it needs (position, velocity, spin). All spheres are
// identical (the paper's monodisperse assemblies), so size and mass are
// scalars rather than arrays.
#include "vec3.hpp"

#include <cstdint>
#include <vector>

namespace dem {

struct Particles {
    std::vector<Vec3> position;   // wrapped into the primary box
    std::vector<Vec3> velocity;   // lab-frame velocity (streaming included)
    std::vector<Vec3> omega;      // angular velocity
    std::vector<std::uint32_t> id; // permanent tag: survives sorting by cell
    std::vector<Vec3> displacement; // relative to the streaming flow since the
                                    // last neighbour rebuild (rebuild criterion)

    double diameter = 1.0;
    double mass = 0.0;
    double inertia = 0.0;         // solid sphere: m d^2 / 10
    // Particles with id < frozen (a rough base) are never moved by the
    // integrator: they keep zero velocity and spin, and the forces on them
    // from mobile particles are still computed (they count in the stress);
    // pairs of two frozen particles are not in the neighbour list.
    std::uint32_t frozen = 0;

    bool isFrozen(std::size_t i) const { return id[i] < frozen; }

    std::size_t size() const { return position.size(); }

    void resize(std::size_t n)
    {
        position.assign(n, Vec3{0, 0, 0});
        velocity.assign(n, Vec3{0, 0, 0});
        omega.assign(n, Vec3{0, 0, 0});
        displacement.assign(n, Vec3{0, 0, 0});
        id.resize(n);
        for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::uint32_t>(i);
    }

    // Sets mass and moment of inertia from the diameter and solid density.
    void setMaterial(double d, double density)
    {
        diameter = d;
        mass = density * 3.14159265358979323846 * d * d * d / 6.0;
        inertia = mass * d * d / 10.0;
    }
};

} // namespace dem
