// The power blend above phiC (issue 13, an extension of the paper's law):
// pHat = (pQS^n + pInt^n)^(1/n) for phi >= phiC, n = blendExponent; n = 1 is
// the paper's additive blend. Expected numbers: hand calculations (python3,
// independently of this code) and properties of the formula.
#include "pressureLaw.hpp"
#include "noFloatingPointTrap.hpp"
#include "pressureLogSlope.hpp"

#include "invalidParameter.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace granular;

namespace
{
ModelConstants withBlend(double n)
{
    ModelConstants c = tableII(0.5);  // phiC 0.587, alphaQS 0.2, alphaInt 0.099
    c.blendExponent = n;
    return c;
}
}  // namespace

TEST(PowerBlend, DefaultIsThePaperAdditiveBlend)
{
    EXPECT_EQ(ModelConstants{}.blendExponent, 1.0);
    EXPECT_EQ(tableII(0.3).blendExponent, 1.0);
    // 0.2 (0.013)^(2/3) + 0.099 (1e-4)^(1/2), by hand.
    EXPECT_NEAR(blendedPressure(0.6, 1e-4, tableII(0.5)), 0.012047549627357754, 1e-15);
}

TEST(PowerBlend, HandComputedValues)
{
    // sqrt(pQS^2 + pInt^2) at (0.6, 1e-4); n = 3 at (0.595, 1e-3) and its quasi-static weight pQS^3/(pQS^3 + pInt^3).
    EXPECT_NEAR(blendedPressure(0.6, 1e-4, withBlend(2.0)), 0.011101779306105829, 1e-15);
    EXPECT_NEAR(blendedPressure(0.595, 1e-3, withBlend(3.0)), 0.008156719957351372, 1e-15);
    EXPECT_NEAR(regimeWeights(0.595, 1e-3, withBlend(3.0)).quasiStatic, 0.9434595933525801, 1e-13);
    // Below phiC the blend is the paper's for every n (harmonic blend, hand value of pressureLawTest).
    EXPECT_NEAR(blendedPressure(0.55, 1e-3, withBlend(3.0)), 1.5264868788347333e-05, 1e-18);
}

TEST(PowerBlend, ReducesToThePaperLawAtTheNeutralExponent)
{
    // n = 1 + 1e-9 goes through the general (scaled) formula, not the n == 1 branch.
    const ModelConstants paper = tableII(0.5), nearOne = withBlend(1.0 + 1e-9);
    for (double phi : {0.588, 0.595, 0.61, 0.65})
        for (double gammaHat : {1e-6, 1e-4, 1e-2, 1.0})
        {
            const double p = blendedPressure(phi, gammaHat, paper);
            EXPECT_NEAR(blendedPressure(phi, gammaHat, nearOne), p, 1e-8 * p) << phi << " " << gammaHat;
            EXPECT_NEAR(regimeWeights(phi, gammaHat, nearOne).quasiStatic, regimeWeights(phi, gammaHat, paper).quasiStatic,
                        1e-8);
            EXPECT_NEAR(volumeFraction(p, gammaHat, nearOne), phi, 1e-8);
        }
}

TEST(PowerBlend, LargeExponentTendsToTheLargerTerm)
{
    const ModelConstants c = withBlend(200.0);
    // pQS = 0.2 (0.013)^(2/3) = 0.0110577..., pInt = 9.9e-4 at 1e-4; pInt = 0.099 at 1.
    EXPECT_NEAR(blendedPressure(0.6, 1e-4, c), 0.2 * std::pow(0.013, 2.0 / 3.0), 1e-12);
    EXPECT_NEAR(blendedPressure(0.6, 1.0, c), 0.099, 1e-12);
    // Both terms equal: 2^(1/n) times either.
    ModelConstants equal = c;
    equal.blendExponent = 4.0;
    const double gammaHat = std::pow(0.2 * std::pow(0.013, 2.0 / 3.0) / 0.099, 2.0);
    EXPECT_NEAR(blendedPressure(0.6, gammaHat, equal), std::pow(2.0, 0.25) * 0.099 * std::sqrt(gammaHat), 1e-15);
    EXPECT_NEAR(regimeWeights(0.6, gammaHat, equal).quasiStatic, 0.5, 1e-12);
}

TEST(PowerBlend, ContinuousAtPhiCForEveryExponent)
{
    // Above phiC, for n >= 1: pInt <= (pQS^n + pInt^n)^(1/n) <= pQS + pInt (Minkowski), so the gap
    // closes like alphaQS eps^(2/3); below phiC the law is the paper's.
    for (double n : {1.5, 2.0, 5.0})
    {
        const ModelConstants c = withBlend(n);
        for (double gammaHat : {1e-8, 1e-4, 1e-2})
        {
            const double pInt = 0.099 * std::sqrt(gammaHat);
            EXPECT_DOUBLE_EQ(blendedPressure(c.phiC, gammaHat, c), pInt);
            for (double eps : {1e-3, 1e-6, 1e-9, 1e-12})
            {
                const double dphi = (c.phiC + eps) - c.phiC;
                const double gap = blendedPressure(c.phiC + dphi, gammaHat, c) - pInt;
                EXPECT_GE(gap, 0.0);
                EXPECT_LE(gap, 0.2 * std::pow(dphi, 2.0 / 3.0) * (1.0 + 1e-12) + 1e-18) << n << " " << gammaHat << " " << eps;
                EXPECT_EQ(blendedPressure(c.phiC - eps, gammaHat, c), blendedPressure(c.phiC - eps, gammaHat, tableII(0.5)));
            }
        }
    }
}

TEST(PowerBlend, MonotoneInPhiAndRate)
{
    for (double n : {0.5, 1.0, 2.0, 6.0})
    {
        const ModelConstants c = withBlend(n);
        for (double logRate = -7.0; logRate <= 0.0; logRate += 0.5)
        {
            const double gammaHat = std::pow(10.0, logRate);
            double previous = 0.0;
            for (double phi = 0.50; phi <= 0.66; phi += 0.001)
            {
                const double p = blendedPressure(phi, gammaHat, c);
                EXPECT_GT(p, previous) << "n " << n << " phi " << phi << " gammaHat " << gammaHat;
                EXPECT_GE(blendedPressure(phi, gammaHat * 1.01, c), p) << "n " << n << " phi " << phi;
                previous = p;
            }
        }
    }
}

TEST(PowerBlend, RateExponentMatchesFiniteDifferences)
{
    const ModelConstants c = withBlend(3.0);
    for (double phi : {0.57, 0.587, 0.59, 0.60, 0.63})
        for (double gammaHat : {1e-7, 1e-5, 1e-3, 1e-1})
            EXPECT_NEAR(pressureRateExponent(phi, gammaHat, c), pressureLogSlope(phi, gammaHat, c), 1e-6)
                << "phi " << phi << " gammaHat " << gammaHat;
}

TEST(PowerBlend, InverseRoundTrips)
{
    for (double n : {0.7, 2.0, 8.0})
    {
        const ModelConstants c = withBlend(n);
        for (double dphi = -0.1; dphi <= 0.08; dphi += 0.0025)
            for (double logRate = -8.0; logRate <= 0.0; logRate += 0.5)
            {
                const double phi = c.phiC + dphi, gammaHat = std::pow(10.0, logRate);
                const double pHat = blendedPressure(phi, gammaHat, c);
                const double back = volumeFraction(pHat, gammaHat, c);
                EXPECT_NEAR(blendedPressure(back, gammaHat, c), pHat, 1e-12 * pHat) << "n " << n << " phi " << phi;
                // phi itself where pHat depends on it (a quasi-static share below ~1e-4 is lost in rounding for large n).
                if (dphi < 0.0 || regimeWeights(phi, gammaHat, c).quasiStatic > 1e-4)
                    EXPECT_NEAR(back, phi, 1e-9) << "n " << n << " phi " << phi << " gammaHat " << gammaHat;
            }
        EXPECT_DOUBLE_EQ(volumeFraction(0.0, 0.0, c), c.phiC);
        EXPECT_GT(volumeFraction(1e-2, 0.0, c), c.phiC);
    }
}

TEST(PowerBlend, ValidateRejectsANonPositiveExponent)
{
    EXPECT_NO_THROW(validate(withBlend(2.0)));
    EXPECT_THROW(validate(withBlend(0.0)), InvalidParameter);
    EXPECT_THROW(validate(withBlend(-1.0)), InvalidParameter);
}

TEST(PowerBlend, NoFloatingPointTrapAtRestAtPhiCOrForLargeExponents)
{
    for (double n : {0.3, 3.0, 300.0}) expectNoFloatingPointTrap(withBlend(n), "n " + std::to_string(n));
}
