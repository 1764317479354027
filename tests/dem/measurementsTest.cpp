// Stress of Eq. (2) against hand calculations; block averaging.
#include "measurements.hpp"
#include "testSystems.hpp"

#include <gtest/gtest.h>

using namespace dem;

TEST(Stress, StaticConfigurationMatchesHandCalculation)
{
    // Particle 0 at the centre; particle 1 overlaps it by 0.1 along x,
    // particle 2 by 0.2 along n = (0, 0.6, 0.8); 1 and 2 do not touch.
    Simulation sim = demTest::makeSystem(
        10.0, {{5.0, 5.0, 5.0}, {5.9, 5.0, 5.0}, {5.0, 5.48, 5.64}}, {});
    ContactSums sums;
    sim.buffers.clear();
    computePairForces(sim.particles, sim.list, sim.box, sim.contact, sim.dt, sim.buffers.units, sim.buffers, 0, 0,
                      static_cast<std::uint32_t>(sim.particles.size()), &sums);
    addOwnerSums(sim.buffers, 0, sim.particles.size(), sums);
    const Sample s = makeSample(sim.particles, sim.box, sums, 0.0, 0.0);
    // r F per contact, k_n = 1:  (0.9)(0.1) xx;  0.48*0.12 yy, 0.64*0.16 zz, 0.48*0.16 yz.
    const double V = 1000.0;
    EXPECT_NEAR(s.stress(0, 0), 0.09 / V, 1e-15);
    EXPECT_NEAR(s.stress(1, 1), 0.0576 / V, 1e-15);
    EXPECT_NEAR(s.stress(2, 2), 0.1024 / V, 1e-15);
    EXPECT_NEAR(s.stress(1, 2), 0.0768 / V, 1e-15);
    EXPECT_NEAR(s.stress(2, 1), 0.0768 / V, 1e-15);
    EXPECT_NEAR(s.stress(0, 2), 0.0, 1e-15);
    EXPECT_NEAR(s.pressure, 0.25 / 3.0 / V, 1e-15);
    EXPECT_NEAR(s.coordination, 4.0 / 3.0, 1e-15);
    EXPECT_NEAR(s.overlapMean, 0.15, 1e-12);
    EXPECT_NEAR(s.overlapMax, 0.2, 1e-12);
}

TEST(Stress, KineticPartUsesVelocityRelativeToStreaming)
{
    ShearSettings settings;
    Simulation sim = demTest::makeSystem(10.0, {{5.0, 5.0, 4.0}}, {{0.04 + 0.02, 0.01, 0.0}}, settings);
    sim.box.shearRate = 0.01; // streaming u_x = 0.01 * z = 0.04 at z = 4
    const Sample s = makeSample(sim.particles, sim.box, ContactSums{}, 0.0, 0.0);
    const double m = 3.14159265358979323846 / 6.0, V = 1000.0;
    EXPECT_NEAR(s.stress(0, 0), m * 4e-4 / V, 1e-16);
    EXPECT_NEAR(s.stress(0, 1), m * 2e-4 / V, 1e-16);
    EXPECT_NEAR(s.stress(1, 1), m * 1e-4 / V, 1e-16);
    EXPECT_NEAR(s.stress(2, 2), 0.0, 1e-18);
    EXPECT_NEAR(s.granularTemperature, 5e-4 / 3.0, 1e-15);
}

TEST(BlockAverage, StandardErrorFromBlockMeans)
{
    // Four blocks of five samples with block means 1, 2, 3, 4.
    std::vector<double> x;
    for (double m : {1.0, 2.0, 3.0, 4.0})
        for (double d : {-0.2, -0.1, 0.0, 0.1, 0.2}) x.push_back(m + d);
    const Statistic s = blockAverage(x, 4);
    EXPECT_NEAR(s.mean, 2.5, 1e-14);
    // sd of {1,2,3,4} = sqrt(5/3); standard error = that / sqrt(4).
    EXPECT_NEAR(s.stdError, std::sqrt(5.0 / 3.0) / 2.0, 1e-14);
    const Statistic r = blockRatio(x, std::vector<double>(x.size(), 2.0), 4);
    EXPECT_NEAR(r.mean, 1.25, 1e-14);
    EXPECT_NEAR(r.stdError, std::sqrt(5.0 / 3.0) / 4.0, 1e-14);
}

TEST(Summary, TransientIsDiscarded)
{
    std::vector<Sample> samples(30);
    for (std::size_t k = 0; k < samples.size(); ++k) {
        samples[k].strain = 0.1 * static_cast<double>(k);
        samples[k].pressure = k < 10 ? 100.0 : 1.0; // transient up to strain 1
        samples[k].shearStress = 0.5;
    }
    const Summary s = summarize(samples, 1.0, 5);
    EXPECT_EQ(s.samples, 20u);
    EXPECT_DOUBLE_EQ(s.pressure.mean, 1.0);
    EXPECT_DOUBLE_EQ(s.stressRatio.mean, 0.5);
    EXPECT_DOUBLE_EQ(s.pressureFluctuation, 0.0);
}
