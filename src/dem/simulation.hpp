#pragma once
// The engine state and one time step. Units: particle diameter d, solid
// density rho_s and normal stiffness k_n are the natural scales (set them to 1
// and every quantity is in the paper's dimensionless form).
#include "contactLaw.hpp"
#include "forces.hpp"
#include "integrator.hpp"
#include "leesEdwardsBox.hpp"
#include "loadBalance.hpp"
#include "neighbourList.hpp"
#include "particles.hpp"

#include <cstdint>
#include <vector>

namespace dem {

struct Simulation {
    Particles particles;
    LeesEdwardsBox box;
    NeighbourList list;
    ForceBuffers buffers;
    ContactParameters contact;
    // Uniform body acceleration on the mobile particles (gravity of a chute;
    // zero in simple shear).
    Vec3 gravity{0, 0, 0};
    // Track displacements for the rebuild test against the least-squares
    // flow refitted at every rebuild (reference), instead of the box's
    // streaming profile: far rarer rebuilds in a chute.
    bool fitReferenceFlow = false;
    ReferenceFlow reference;
    double dt = 0.0;
    double time = 0.0;
    std::uint64_t steps = 0;
    int threads = 1;

    // Per thread: the owners of its pairs for the forces now held, which are
    // also the particles it kicks.
    std::vector<OwnerRange> ranges;
    LoadBalance balance;

    // Per-thread scratch (sized once by setThreads).
    std::vector<KickSummary> kickSummary;
    std::vector<ContactSums> threadSums;
};

// Number of worker threads actually usable (1 without OpenMP).
int availableThreads(int requested);

// Sizes buffers and scratch for the particle count and thread count.
void setThreads(Simulation& sim, int threads);

// Evaluates the forces of the current state (rebuilding the neighbour list)
// without moving anything or advancing the tangential springs; needed after
// any discontinuous change of state.
void refreshForces(Simulation& sim);

// `steps` velocity-Verlet steps; with `sums` non-null the contact sums of the
// last step's configuration are returned (for the stress of Eq. 2). Throws
// std::runtime_error if velocities stop being finite (the run blew up).
void advance(Simulation& sim, std::uint64_t steps, ContactSums* sums = nullptr);

// One step (advance by 1).
void step(Simulation& sim, ContactSums* sums = nullptr);

// Sets the Lees-Edwards shear and the linear streaming profile u_x = rate*z
// on top of the current peculiar velocities (spins are reset).
void startShear(Simulation& sim, double shearRate);

} // namespace dem
