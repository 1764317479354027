// Whole-system dynamics: conservation, robustness under shear, threads.
#include "packing.hpp"
#include "testSystems.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace dem;

TEST(Dynamics, MomentumConservedInPeriodicBoxWithoutShear)
{
    ShearSettings s;
    s.particles = 300;
    s.phi = 0.6;
    s.compressionSteps = 2000;
    s.relaxSteps = 0;
    Simulation sim = prepare(s);
    Random rng(3);
    double scale = 0.0;
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        sim.particles.velocity[i] = {0.1 * (rng.uniform() - 0.5), 0.1 * (rng.uniform() - 0.5),
                                     0.1 * (rng.uniform() - 0.5)};
        sim.particles.omega[i] = {rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
        scale += sim.particles.mass * norm(sim.particles.velocity[i]);
    }
    refreshForces(sim);
    const Vec3 p0 = demTest::totalMomentum(sim);
    std::size_t maxContacts = 0;
    for (int k = 0; k < 2000; ++k) {
        ContactSums sums;
        step(sim, &sums);
        maxContacts = std::max(maxContacts, sums.contacts);
    }
    ASSERT_GT(maxContacts, 100u) << "the test needs colliding particles";
    const Vec3 p1 = demTest::totalMomentum(sim);
    EXPECT_LT(norm(p1 - p0), 1e-12 * scale);
}

TEST(Dynamics, DenseShearedPackingKeepsAllParticles)
{
    const std::size_t n = 300;
    Simulation sim = demTest::shearedPacking(n, 0.62, 0.5, 1e-2, 1.0);
    // Positions are wrapped into the box at every neighbour rebuild.
    refreshForces(sim);
    std::vector<std::uint32_t> ids = sim.particles.id;
    std::sort(ids.begin(), ids.end());
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(ids[i], i) << "particle lost or duplicated";
    for (const Vec3& r : sim.particles.position) {
        ASSERT_TRUE(r.x >= 0 && r.x < sim.box.length.x);
        ASSERT_TRUE(r.y >= 0 && r.y < sim.box.length.y);
        ASSERT_TRUE(r.z >= 0 && r.z < sim.box.length.z);
    }
    ContactSums sums;
    for (int k = 0; k < 100; ++k) step(sim, &sums);
    const Sample smp = makeSample(sim.particles, sim.box, sums, 0, 0);
    EXPECT_GT(smp.coordination, 3.0) << "dense packing should be in contact";
    EXPECT_LT(smp.overlapMean, 0.07) << "paper's bound on the mean overlap";
    EXPECT_LT(smp.overlapMax, 0.2);
    EXPECT_GT(smp.pressure, 0.0);
    EXPECT_GT(smp.shearStress, 0.0);
}

TEST(Dynamics, TwoThreadsReproduceOneThread)
{
    const Simulation start = demTest::shearedPacking(400, 0.6, 0.5, 1e-2, 0.2);
    Simulation one = start, two = start;
    refreshForces(one); // both start from forces of the same (end-of-step) state
    setThreads(two, 2);
    refreshForces(two);
    if (two.threads < 2) GTEST_SKIP() << "built without OpenMP";
    double worst = 0.0;
    for (int k = 0; k < 200; ++k) {
        ContactSums a, b;
        step(one, &a);
        step(two, &b);
        worst = std::max(worst, std::fabs(a.virial(0, 2) - b.virial(0, 2)) / std::fabs(a.virial(0, 2)));
    }
    EXPECT_LT(worst, 1e-8);
    // And two threads are deterministic run to run.
    Simulation again = start;
    setThreads(again, 2);
    refreshForces(again);
    Simulation twoAgain = start;
    setThreads(twoAgain, 2);
    refreshForces(twoAgain);
    for (int k = 0; k < 200; ++k) {
        step(again);
        step(twoAgain);
    }
    for (std::size_t i = 0; i < again.particles.size(); ++i)
        ASSERT_EQ(again.particles.position[i].x, twoAgain.particles.position[i].x);
}
