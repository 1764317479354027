// Fixed-point force units: no contact the law can produce exceeds its share
// of the 64-bit range, and the units are not needlessly coarse.
#include "contactLaw.hpp"
#include "fixedPoint.hpp"
#include "packing.hpp"
#include "shearRun.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace dem;

namespace {

Vec3 randomVector(Random& rng, double length)
{
    Vec3 v{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
    return (length / norm(v)) * v;
}

} // namespace

TEST(FixedPoint, NoContactExceedsTheBoundBehindTheUnits)
{
    Random rng(17);
    for (const char* law : {"hooke", "hertz"})
        for (double mu : {0.0, 0.5, 1.0})
            for (double gammaT : {0.0, 0.3}) {
                ShearSettings s;
                s.model = parseContactModel(law);
                s.mu = mu;
                ContactParameters p = contactParameters(s);
                p.gammaT = gammaT;
                const double maxRelativeSpeed = 3.0;
                const ContactBound bound = contactBound(p, maxRelativeSpeed);
                double worstForce = 0.0, worstTorque = 0.0;
                for (int k = 0; k < 20000; ++k) {
                    // Overlaps up to the whole diameter, the fastest approach and
                    // separation, sliding and sticking springs.
                    const double dist = p.diameter * std::max(1e-6, rng.uniform());
                    const Vec3 r = randomVector(rng, dist);
                    const Vec3 dv = randomVector(rng, maxRelativeSpeed * rng.uniform());
                    Vec3 history = randomVector(rng, 10.0 * p.diameter * rng.uniform());
                    const ContactForce c = contactForce(p, r, dv, randomVector(rng, 10.0), history, 0.01);
                    worstForce = std::max(worstForce, norm(c.force));
                    worstTorque = std::max(worstTorque, norm(c.torque));
                }
                EXPECT_LE(worstForce, bound.force) << law << " mu " << mu;
                EXPECT_LE(worstTorque, bound.torque) << law << " mu " << mu;
                // Not needlessly loose: the units keep all the resolution they can.
                EXPECT_GT(worstForce, 0.6 * bound.force) << law << " mu " << mu;
                if (mu > 0) {
                    EXPECT_GT(worstTorque, 0.6 * bound.torque) << law << " mu " << mu;
                }
            }
}

TEST(FixedPoint, UnitsKeepTheBoundOfEveryContactOfAParticleInRange)
{
    const ContactParameters p = contactParameters(ShearSettings{});
    for (std::uint32_t contacts : {1u, 12u, 24u, 100u}) {
        const FixedPointScale u = fixedPointScale(p, 0.5, contacts);
        const ContactBound b = contactBound(p, 0.5);
        EXPECT_LE(contacts * b.force * u.force, 0x1p62);
        EXPECT_GT(contacts * b.force * u.force, 0x1p61) << "largest power of two that fits";
        EXPECT_LE(contacts * b.torque * u.torque, 0x1p62);
    }
}

TEST(FixedPoint, UnitsArePowersOfTwoAndVanishForNonFiniteSpeeds)
{
    const ContactParameters p = contactParameters(ShearSettings{});
    const FixedPointScale u = fixedPointScale(p, 0.1, 12);
    int e;
    EXPECT_EQ(std::frexp(u.force, &e), 0.5);
    EXPECT_EQ(std::frexp(u.torque, &e), 0.5);
    EXPECT_EQ(fixedPointScale(p, std::numeric_limits<double>::quiet_NaN(), 12).force, 0.0);
    EXPECT_EQ(fixedPointScale(p, std::numeric_limits<double>::infinity(), 12).force, 0.0);
}

TEST(FixedPoint, RoundTripKeepsSeventeenDigitsOfTheBound)
{
    const ContactParameters p = contactParameters(ShearSettings{});
    const FixedPointScale u = fixedPointScale(p, 0.1, 12);
    for (double f : {1e-9, 3.3e-4, 0.0123, 0.7}) {
        const double back = fromFixed(FixedVec3{toFixed(f, u.force), 0, 0}, 1.0 / u.force).x;
        EXPECT_LE(std::fabs(back - f), 0.5 / u.force);
        EXPECT_LT(0.5 / u.force, 1e-16 * (1.0 + p.mu) * p.kn * p.diameter) << "resolution";
    }
}
