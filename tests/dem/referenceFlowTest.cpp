// The rebuild test against a fitted reference flow (a chute's): the fit
// itself, and that pairs brought together by the reference's own shear are
// listed before they touch (the affine bound), which the displacements
// alone would never notice.
#include "integrator.hpp"
#include "simulation.hpp"
#include "testSystems.hpp"

#include <gtest/gtest.h>

using namespace dem;

TEST(ReferenceFlow, FitRecoversALinearProfileAndSkipsFrozenParticles)
{
    Particles p;
    p.resize(6);
    p.frozen = 2; // ids 0 and 1: their (impossible) velocities must not count
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double z = 0.5 + 1.7 * static_cast<double>(i);
        p.position[i] = {0.3 * static_cast<double>(i), 1.0, z};
        p.velocity[i] = {p.isFrozen(i) ? 50.0 : 0.25 * z - 0.4, 0.1, -0.2};
    }
    const ReferenceFlow f = fittedReferenceFlow(p);
    EXPECT_NEAR(f.rate, 0.25, 1e-12);
    EXPECT_NEAR(f.speed, -0.4, 1e-12);

    p.frozen = 5; // one mobile particle: no line
    const ReferenceFlow none = fittedReferenceFlow(p);
    EXPECT_EQ(none.rate, 0.0);
    EXPECT_EQ(none.speed, 0.0);
}

namespace {

// Sphere B (id 1) overtakes sphere A (id 0) 0.95 d above it: they touch
// only while |dx| < 0.31 d. Both move exactly with the line through their
// velocities, so with a fitted reference their displacements stay zero and
// only the affine bound can call the rebuild that lists the pair.
Simulation overtaking(bool fitted)
{
    Simulation sim = demTest::makeSystem(10.0, {{2.0, 5.0, 3.0}, {5.0, 5.0, 3.95}},
                                         {{0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}});
    sim.fitReferenceFlow = fitted;
    refreshForces(sim);
    return sim;
}

Vec3 velocityOf(const Simulation& sim, std::uint32_t id)
{
    return sim.particles.velocity[demTest::indexOf(sim, id)];
}

} // namespace

TEST(ReferenceFlow, PairsClosingThroughTheReferenceShearAreListedBeforeTheyTouch)
{
    Simulation fitted = overtaking(true), everyStep = overtaking(false);
    ASSERT_NEAR(fitted.reference.rate, -1.0 / 0.95, 1e-12);
    const int steps = static_cast<int>(4.0 / fitted.dt); // B passes A by about 1 d
    for (int k = 0; k < steps; ++k) {
        requestRebuild(everyStep.list);
        step(everyStep);
        step(fitted);
    }
    // The collision happened (B was deflected upwards) ...
    const Vec3 b = velocityOf(everyStep, 1);
    ASSERT_GT(b.z, 1e-3);
    // ... and the fitted run saw the same one, with far fewer rebuilds.
    const Vec3 bf = velocityOf(fitted, 1);
    EXPECT_NEAR(bf.x, b.x, 1e-12);
    EXPECT_NEAR(bf.z, b.z, 1e-12);
    EXPECT_LT(fitted.list.builds * 3, everyStep.list.builds);
}
