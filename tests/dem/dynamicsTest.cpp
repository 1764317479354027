// Whole-system dynamics: conservation, robustness under shear, threads.
#include "packing.hpp"
#include "testSystems.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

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

TEST(Dynamics, AnyThreadCountGivesBitIdenticalResults)
{
    // Forces are summed in fixed point, so neither the thread count nor the
    // (speed-balanced, hence timing-dependent) split of the work among
    // threads may change a single bit.
    const Simulation start = demTest::shearedPacking(400, 0.6, 0.5, 1e-2, 0.2);
    std::vector<Simulation> runs;
    for (int threads : {1, 2, 3}) {
        Simulation sim = start;
        setThreads(sim, threads);
        refreshForces(sim);
        runs.push_back(sim);
    }
    if (runs[1].threads < 2) GTEST_SKIP() << "built without OpenMP";
    std::vector<ContactSums> sums(runs.size());
    for (int k = 0; k < 40; ++k)
        for (std::size_t r = 0; r < runs.size(); ++r) advance(runs[r], 10, &sums[r]);
    ASSERT_GT(runs[0].list.builds, start.list.builds) << "the test needs neighbour rebuilds";
    for (std::size_t r = 1; r < runs.size(); ++r) {
        ASSERT_EQ(runs[r].particles.id, runs[0].particles.id) << runs[r].threads << " threads";
        for (std::size_t i = 0; i < runs[0].particles.size(); ++i) {
            const Vec3 a = runs[0].particles.position[i], b = runs[r].particles.position[i];
            const Vec3 va = runs[0].particles.velocity[i], vb = runs[r].particles.velocity[i];
            const Vec3 wa = runs[0].particles.omega[i], wb = runs[r].particles.omega[i];
            ASSERT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z) << runs[r].threads << " threads, particle " << i;
            ASSERT_TRUE(va.x == vb.x && va.y == vb.y && va.z == vb.z) << runs[r].threads << " threads, particle " << i;
            ASSERT_TRUE(wa.x == wb.x && wa.y == wb.y && wa.z == wb.z) << runs[r].threads << " threads, particle " << i;
        }
        EXPECT_EQ(sums[r].contacts, sums[0].contacts);
        EXPECT_EQ(sums[r].virial(0, 2), sums[0].virial(0, 2)) << "contact sums are added per thread, in order";
    }
}

TEST(Dynamics, ContactForcesCancelExactly)
{
    // Every contact adds +F to one particle and -F to the other in the same
    // integer units: the total contact force is exactly zero.
    Simulation sim = demTest::shearedPacking(300, 0.6, 0.5, 1e-2, 0.1, 2);
    refreshForces(sim);
    std::int64_t sum[6] = {0, 0, 0, 0, 0, 0};
    std::size_t nonZero = 0;
    for (int t = 0; t < sim.threads; ++t)
        for (std::size_t i = 0; i < sim.particles.size(); ++i) {
            const FixedVec3 f = sim.buffers.force[t][i];
            sum[0] += f.x;
            sum[1] += f.y;
            sum[2] += f.z;
            nonZero += (f.x != 0);
        }
    ASSERT_GT(nonZero, 100u) << "the test needs contacts";
    EXPECT_EQ(sum[0], 0);
    EXPECT_EQ(sum[1], 0);
    EXPECT_EQ(sum[2], 0);
}

TEST(Dynamics, BlownUpRunThrowsNamingTheStep)
{
    Simulation sim = demTest::shearedPacking(200, 0.58, 0.5, 1e-2, 0.05);
    sim.particles.velocity[7].x = std::nan("");
    try {
        advance(sim, 5);
        FAIL() << "a non-finite velocity must stop the run";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("non-finite particle velocity at step"), std::string::npos) << e.what();
    }
}
