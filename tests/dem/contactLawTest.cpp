// Binary collisions and the Coulomb limit of the contact law (Eq. 1).
#include "contactLaw.hpp"
#include "testSystems.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace dem;

namespace {

struct Collision {
    double restitution;   // -v_rel,out / v_rel,in
    double contactTime;
    double maxOverlap;
};

// Head-on collision of two spheres approaching with relative speed v along x.
Collision headOn(ContactModel model, double restitution, double v, double dtFraction = 50.0)
{
    ShearSettings s;
    s.model = model;
    s.restitution = restitution;
    s.dtFraction = dtFraction;
    Simulation sim = demTest::makeSystem(10.0, {{4.0, 5.0, 5.0}, {5.0 + 1e-9, 5.0, 5.0}},
                                         {{0.5 * v, 0, 0}, {-0.5 * v, 0, 0}}, s);
    Collision c{0, 0, 0};
    double tStart = -1.0;
    for (int k = 0; k < 200000; ++k) {
        ContactSums sums;
        step(sim, &sums);
        if (sums.contacts > 0) {
            if (tStart < 0) tStart = sim.time - sim.dt;
            c.maxOverlap = std::max(c.maxOverlap, sums.overlapMax);
        } else if (tStart >= 0) {
            c.contactTime = sim.time - sim.dt - tStart;
            break;
        }
    }
    const std::size_t a = demTest::indexOf(sim, 0), b = demTest::indexOf(sim, 1);
    c.restitution = (sim.particles.velocity[b].x - sim.particles.velocity[a].x) / v;
    return c;
}

} // namespace

TEST(ContactLaw, DampingFormulaInvertsRestitution)
{
    const double kn = 1.0, meff = 0.3;
    const double g = dampingFromRestitution(0.7, kn, meff);
    const double pi = 3.14159265358979323846;
    EXPECT_NEAR(std::exp(-g * pi / std::sqrt(4 * kn / meff - g * g)), 0.7, 1e-14);
    EXPECT_DOUBLE_EQ(dampingFromRestitution(1.0, kn, meff), 0.0);
}

TEST(ContactLaw, LinearSpringDashpotRestitution)
{
    const double meff = 3.14159265358979323846 / 12.0;
    const double g = dampingFromRestitution(0.7, 1.0, meff);
    const double tc = 3.14159265358979323846 / std::sqrt(1.0 / meff - 0.25 * g * g);
    for (double v : {1e-3, 1e-2, 1e-1}) {
        // Resolved collision (dt = t_c/500): the paper's formula within 1e-3.
        const Collision fine = headOn(ContactModel::hooke, 0.7, v, 500.0);
        EXPECT_NEAR(fine.restitution, 0.7, 1e-3) << "impact speed " << v;
        EXPECT_NEAR(fine.contactTime, tc, 0.01 * tc);
        // Production step t_c/50: velocity Verlet (as LAMMPS' nve/sphere) has
        // a first-order error in e; it must shrink tenfold with dt.
        const Collision coarse = headOn(ContactModel::hooke, 0.7, v, 50.0);
        std::printf("[ lsd      ] impact speed %.0e: e = %.5f at t_c/50, %.5f at t_c/500\n", v,
                    coarse.restitution, fine.restitution);
        EXPECT_NEAR(coarse.restitution, 0.7, 1e-2);
        EXPECT_NEAR((coarse.restitution - 0.7) / (fine.restitution - 0.7), 10.0, 1.0);
    }
}

TEST(ContactLaw, UndampedHertzConservesEnergyAndFollowsHertzTheory)
{
    const double v = 0.05;
    const Collision c = headOn(ContactModel::hertz, 1.0, v, 200.0);
    EXPECT_NEAR(c.restitution, 1.0, 1e-3);
    // F = K delta^{3/2} with K = k_n / sqrt(d): delta_max = (5 m_eff v^2/(4K))^{2/5},
    // t_c = 2 delta_max/v * int_0^1 (1 - x^{5/2})^{-1/2} dx, the integral being
    // (2/5) B(2/5, 1/2).
    const double meff = 3.14159265358979323846 / 12.0;
    const double dmax = std::pow(5.0 * meff * v * v / 4.0, 0.4);
    const double integral =
        0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
    EXPECT_NEAR(c.maxOverlap, dmax, 0.01 * dmax);
    EXPECT_NEAR(c.contactTime, 2.0 * dmax / v * integral, 0.02 * 2.0 * dmax / v * integral);
}

TEST(ContactLaw, HertzRestitutionIsReported)
{
    // With f = sqrt(delta/d) on the dashpot too, the Hertzian restitution is
    // not the LSD value e = 0.7 and depends on the impact speed; report it.
    for (double v : {1e-3, 1e-2, 1e-1}) {
        const Collision c = headOn(ContactModel::hertz, 0.7, v, 200.0);
        std::printf("[ hertz    ] impact speed %.0e: restitution %.4f (LSD parameters e = 0.7)\n", v,
                    c.restitution);
        EXPECT_GT(c.restitution, 0.0);
        EXPECT_LT(c.restitution, 1.0);
        EXPECT_GT(std::fabs(c.restitution - 0.7), 1e-3);
    }
}

TEST(ContactLaw, CoulombSlidingCapsTangentialForce)
{
    ContactParameters p;
    p.kn = 1.0;
    p.kt = 2.0 / 7.0;
    p.mu = 0.5;
    p.meff = 0.25;
    p.gammaN = 0.0;
    const double dt = 0.01, slip = 0.02; // constant tangential slip along y
    const Vec3 r{0.9, 0.0, 0.0};         // overlap 0.1 along x, |F_n| = 0.1
    Vec3 history{0, 0, 0};
    for (int k = 1; k <= 2000; ++k) {
        const ContactForce c = contactForce(p, r, {0, slip, 0}, {0, 0, 0}, history, dt);
        const double elastic = p.kt * slip * dt * k; // spring force before sliding
        const double expected = std::min(elastic, p.mu * 0.1);
        ASSERT_NEAR(c.force.x, 0.1, 1e-14);
        ASSERT_NEAR(-c.force.y, expected, 1e-12) << "step " << k;
        ASSERT_NEAR(c.force.z, 0.0, 1e-14);
        // Torque on i about its centre: (-d/2 n) x F_t.
        ASSERT_NEAR(c.torque.z, -0.5 * c.force.y, 1e-14);
    }
    // On sliding the spring is truncated to what the Coulomb force allows.
    EXPECT_NEAR(history.y, p.mu * 0.1 / p.kt, 1e-12);
}

TEST(ContactLaw, TangentialSpringStaysInTangentPlane)
{
    ContactParameters p;
    p.mu = 10.0;
    p.meff = 0.25;
    Vec3 history{0.0, 0.01, 0.0};
    // The contact normal has turned to n = (cos a, sin a, 0): the stored spring
    // is projected onto the new tangent plane, u - (u.n) n.
    const double a = 0.1;
    const Vec3 r{0.95 * std::cos(a), 0.95 * std::sin(a), 0.0};
    contactForce(p, r, {0, 0, 0}, {0, 0, 0}, history, 0.0);
    EXPECT_NEAR(history.x, -0.01 * std::sin(a) * std::cos(a), 1e-15);
    EXPECT_NEAR(history.y, 0.01 * (1.0 - std::sin(a) * std::sin(a)), 1e-15);
    EXPECT_NEAR(history.z, 0.0, 1e-15);
}

TEST(ContactLaw, UnknownModelIsRejected)
{
    EXPECT_EQ(parseContactModel("hertz"), ContactModel::hertz);
    EXPECT_THROW(parseContactModel("jkr"), std::invalid_argument);
}
