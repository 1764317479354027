#include "pressureLaw.hpp"
#include "pressureLogSlope.hpp"

#include "invalidParameter.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>

using namespace granular;

namespace
{
const ModelConstants mu05 = tableII(0.5);  // phiC = 0.587

// d ln pHat / d ln gammaHat by central differences of the law itself.
double logSlope(double phi, double gammaHat)
{
    return pressureLogSlope(phi, gammaHat, mu05);
}
}  // namespace

TEST(PressureLaw, QuasiStaticAsymptoteIsRateIndependent)
{
    EXPECT_NEAR(logSlope(0.62, 1e-10), 0.0, 1e-3);
    EXPECT_EQ(regime(0.62, 1e-10, mu05), Regime::quasiStatic);
}

TEST(PressureLaw, InertialAsymptoteIsBagnold)
{
    EXPECT_NEAR(logSlope(0.55, 1e-10), 2.0, 1e-3);
    EXPECT_EQ(regime(0.55, 1e-10, mu05), Regime::inertial);
}

TEST(PressureLaw, IntermediateAsymptoteHasSlopeOneHalf)
{
    EXPECT_NEAR(logSlope(mu05.phiC, 1e-6), 0.5, 1e-9);  // at phiC for any rate
    EXPECT_NEAR(logSlope(0.62, 1e2), 0.5, 2e-2);         // far above phiC at high rate
    EXPECT_NEAR(logSlope(0.55, 1e2), 0.5, 2e-2);         // far below phiC at high rate
    EXPECT_EQ(regime(0.55, 1e2, mu05), Regime::intermediate);
}

TEST(PressureLaw, ExponentMatchesFiniteDifferences)
{
    for (double phi : {0.5, 0.57, 0.586, 0.587, 0.59, 0.63})
        for (double gammaHat : {1e-8, 1e-5, 1e-3, 1e-1})
            EXPECT_NEAR(pressureRateExponent(phi, gammaHat, mu05), logSlope(phi, gammaHat), 1e-6)
                << "phi " << phi << " gammaHat " << gammaHat;
}

TEST(PressureLaw, HandComputedValues)
{
    // alphaQS |0.6-0.587|^(2/3) + alphaInt (1e-4)^(1/2), and the harmonic blend at 0.55, 1e-3,
    // evaluated independently of this code.
    EXPECT_NEAR(blendedPressure(0.6, 1e-4, mu05), 0.012047549627357754, 1e-15);
    EXPECT_NEAR(blendedPressure(0.55, 1e-3, mu05), 1.5264868788347333e-05, 1e-18);
}

TEST(PressureLaw, ContinuousAtPhiC)
{
    // Both one-sided limits reach pInt: the gap to the value at phiC closes like
    // alphaQS eps^(2/3) above phiC and below it as pInt - p = pInt^2/(pInt + pInert)
    // <= pInt^2 eps^2 / (alphaInert gammaHat^2).
    for (double gammaHat : {1e-9, 1e-5, 1e-2})
    {
        const double atPhiC = blendedPressure(mu05.phiC, gammaHat, mu05);
        EXPECT_DOUBLE_EQ(atPhiC, mu05.alphaInt * std::sqrt(gammaHat));
        for (double eps : {1e-3, 1e-6, 1e-9, 1e-12})
        {
            const double dphi = (mu05.phiC + eps) - mu05.phiC;  // eps as represented next to phiC
            const double above = blendedPressure(mu05.phiC + dphi, gammaHat, mu05) - atPhiC;
            const double phiBelow = mu05.phiC - dphi;
            const double dBelow = mu05.phiC - phiBelow;
            const double below = atPhiC - blendedPressure(phiBelow, gammaHat, mu05);
            EXPECT_NEAR(above, mu05.alphaQS * std::pow(dphi, 2.0 / 3.0), 1e-6 * above + 1e-15);
            EXPECT_GE(below, 0.0);
            const double rounding = 4e-16 * atPhiC;
            EXPECT_LE(below, atPhiC * atPhiC * dBelow * dBelow / (mu05.alphaInert * gammaHat * gammaHat) + rounding);
        }
    }
}

TEST(PressureLaw, RegularAtRestAndAtPhiC)
{
    EXPECT_EQ(blendedPressure(0.55, 0.0, mu05), 0.0);
    EXPECT_EQ(blendedPressure(mu05.phiC, 0.0, mu05), 0.0);
    EXPECT_GT(blendedPressure(0.60, 0.0, mu05), 0.0);  // a jammed packing carries pressure at rest
}

TEST(PressureLaw, InverseRoundTripsOverAGridOfStates)
{
    for (double mu : {0.0, 0.1, 0.3, 0.5, 1.0})
    {
        const ModelConstants c = tableII(mu);
        for (double dphi = -0.15; dphi <= 0.08; dphi += 0.0025)
        {
            for (double logRate = -9.0; logRate <= 0.0; logRate += 0.5)
            {
                const double phi = c.phiC + dphi, gammaHat = std::pow(10.0, logRate);
                const double pHat = blendedPressure(phi, gammaHat, c);
                const double back = volumeFraction(pHat, gammaHat, c);
                EXPECT_NEAR(back, phi, 1e-10) << "mu " << mu << " phi " << phi << " gammaHat " << gammaHat;
                EXPECT_NEAR(blendedPressure(back, gammaHat, c), pHat, 1e-10 * pHat);
            }
        }
        // Right at and within 1e-12 of phiC.
        for (double phi : {c.phiC - 1e-12, c.phiC, c.phiC + 1e-12})
            EXPECT_NEAR(volumeFraction(blendedPressure(phi, 1e-4, c), 1e-4, c), phi, 1e-10);
    }
}

TEST(PressureLaw, InverseAtTheLimits)
{
    EXPECT_EQ(volumeFraction(0.0, 1e-3, mu05), 0.0);             // no pressure while shearing: no packing
    EXPECT_DOUBLE_EQ(volumeFraction(0.0, 0.0, mu05), mu05.phiC); // at rest with no load: at jamming
    EXPECT_GT(volumeFraction(1e-2, 0.0, mu05), mu05.phiC);       // static and loaded: jammed
    EXPECT_EQ(volumeFraction(1e-30, 1.0, mu05), 0.0);            // clamped, never negative
}

TEST(PressureLaw, RejectsInvalidStates)
{
    EXPECT_THROW(blendedPressure(-0.1, 1e-3, mu05), InvalidParameter);
    EXPECT_THROW(blendedPressure(0.6, -1e-3, mu05), InvalidParameter);
    EXPECT_THROW(volumeFraction(-1e-3, 1e-3, mu05), InvalidParameter);
    try
    {
        volumeFraction(-1.0, 1e-3, mu05);
        FAIL();
    }
    catch (const InvalidParameter& e)
    {
        EXPECT_EQ(e.name(), "pHat");
        EXPECT_NE(std::string(e.what()).find("[0, inf)"), std::string::npos) << e.what();
    }
}

TEST(PressureLaw, InverseHasNoFloatingPointTrapForTinyPressuresAndRates)
{
    // pHat pInt underflowed to 0 for pHat ~ 1e-320 (a relaxed pressure decaying in
    // the air, p ~ 1e-310 Pa), and alphaInert gammaHat^2 for gammaHat ~ 1e-160:
    // 0/0 or x/0 inside the inverse, an FPE under FOAM_SIGFPE.
    const ModelConstants& c = mu05;
    for (double pHat : {4.9e-324, 1e-320, 1e-310, 1e-300, 1e-200})
        for (double gammaHat : {1e-300, 1e-160, 1e-13, 1e-6})
        {
            std::feclearexcept(FE_ALL_EXCEPT);
            const double phi = volumeFraction(pHat, gammaHat, c);
            EXPECT_EQ(std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW), 0) << pHat << " " << gammaHat;
            EXPECT_TRUE(phi >= 0.0 && phi <= c.phiC) << pHat << " " << gammaHat << " " << phi;
        }
    // Where the result is representable it is the closed form, worked out in logarithms by hand:
    // pHat = 1e-320, gammaHat = 1e-13: pInt = 0.099e-6.5, |phi - phiC| = sqrt(0.021e-26 (pInt - pHat)/(pHat pInt))
    // = sqrt(0.021e-26/1e-320) = sqrt(2.1e292) = 1.449e146 > phiC: no packing, 0.
    EXPECT_EQ(volumeFraction(1e-320, 1e-13, c), 0.0);
    // pHat = 1e-310 and gammaHat = 1e-160: |phi - phiC| = sqrt(0.021e-320 / 1e-310) = sqrt(2.1e-12) = 1.4491e-6.
    EXPECT_NEAR(volumeFraction(1e-310, 1e-160, c), 0.587 - std::sqrt(2.1e-12), 1e-15);
}
