// The dense inertial blend above phiC (issue 13, an extension of the paper's
// law): pHat = pQS + (pInt^2 + w pQS pDense)/(pInt + w pQS), pDense =
// alphaDense gammaHat^2, w = denseBlend in [0, 1]; w = 0 is the paper's sum.
// Expected numbers: hand calculations (python3, independently of this code)
// and properties of the formula.
#include "pressureLaw.hpp"
#include "noFloatingPointTrap.hpp"
#include "pressureLogSlope.hpp"

#include "invalidParameter.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace granular;

namespace
{
ModelConstants withDenseBlend(double w, double alphaDense = 2.0)
{
    ModelConstants c = tableII(0.5);  // phiC 0.587, alphaQS 0.2, alphaInt 0.099
    c.denseBlend = w;
    c.alphaDense = alphaDense;
    return c;
}
}  // namespace

TEST(DenseInertialBlend, OffByDefaultAndThePaperLawAtWeightZero)
{
    EXPECT_EQ(ModelConstants{}.denseBlend, 0.0);
    EXPECT_EQ(tableII(0.3).denseBlend, 0.0);
    // w = 0 with any alphaDense is the paper's law, bit for bit, on both sides of phiC.
    const ModelConstants paper = tableII(0.5), off = withDenseBlend(0.0, 5.0);
    for (double phi : {0.55, 0.587, 0.6, 0.65})
        for (double gammaHat : {0.0, 1e-5, 1e-2, 0.3})
        {
            EXPECT_EQ(blendedPressure(phi, gammaHat, off), blendedPressure(phi, gammaHat, paper));
            EXPECT_EQ(pressureRateExponent(phi, gammaHat, off), pressureRateExponent(phi, gammaHat, paper));
        }
}

TEST(DenseInertialBlend, HandComputedValues)
{
    // (0.6, 1e-2): pQS = 0.2 (0.013)^(2/3), pInt = 0.0099, pDense = 2e-4.
    EXPECT_NEAR(blendedPressure(0.6, 1e-2, withDenseBlend(1.0)), 0.015839669279105753, 1e-15);
    EXPECT_NEAR(blendedPressure(0.6, 1e-2, withDenseBlend(0.5)), 0.017481634245850045, 1e-15);
    EXPECT_NEAR(regimeWeights(0.6, 1e-2, withDenseBlend(1.0)).quasiStatic, 0.6980922033482011, 1e-13);
    EXPECT_NEAR(blendedPressure(0.61, 1e-4, withDenseBlend(1.0)), 0.016232275863900487, 1e-15);
    // Below phiC the law is the paper's for every w (hand value of pressureLawTest).
    EXPECT_NEAR(blendedPressure(0.55, 1e-3, withDenseBlend(1.0)), 1.5264868788347333e-05, 1e-18);
}

TEST(DenseInertialBlend, ContinuousAtPhiCAtEveryRate)
{
    for (double w : {0.3, 1.0})
    {
        const ModelConstants c = withDenseBlend(w);
        for (double gammaHat : {1e-6, 1e-3, 1e-1, 1.0})
        {
            const double pInt = c.alphaInt * std::sqrt(gammaHat);
            EXPECT_NEAR(blendedPressure(c.phiC, gammaHat, c), pInt, 1e-14 * pInt);
            // pQS ~ (phi - phiC)^(2/3): 2e-11 at 1e-15 above phiC.
            EXPECT_NEAR(blendedPressure(c.phiC + 1e-15, gammaHat, c), pInt, 1e-6 * pInt) << "w " << w;
            EXPECT_NEAR(blendedPressure(c.phiC - 1e-15, gammaHat, c), pInt, 1e-6 * pInt) << "w " << w;
        }
    }
}

TEST(DenseInertialBlend, FarAboveJammingTheRatePartIsTheDenseTerm)
{
    // pQS >> pInt: pHat -> pQS + pDense (the intermediate term has given way).
    const ModelConstants c = withDenseBlend(1.0, 2.0);
    const double phi = 0.65, gammaHat = 1e-6;
    const double pQS = c.alphaQS * std::pow(phi - c.phiC, 2.0 / 3.0), pInt = c.alphaInt * 1e-3;
    EXPECT_NEAR(blendedPressure(phi, gammaHat, c) - pQS, pInt * pInt / pQS, 1e-2 * pInt * pInt / pQS);
    EXPECT_LT(blendedPressure(phi, gammaHat, c) - pQS, 0.01 * pInt);  // the paper's law would add pInt
}

TEST(DenseInertialBlend, MonotoneInPhiAndRateForEveryAllowedWeight)
{
    for (double w : {0.1, 0.5, 1.0})
        for (double alphaDense : {0.0, 2.0, 50.0})
        {
            const ModelConstants c = withDenseBlend(w, alphaDense);
            for (double logRate = -7.0; logRate <= 0.0; logRate += 0.5)
            {
                const double gammaHat = std::pow(10.0, logRate);
                double previous = 0.0;
                for (double phi = 0.50; phi <= 0.66; phi += 0.0005)
                {
                    const double p = blendedPressure(phi, gammaHat, c);
                    EXPECT_GT(p, previous) << "w " << w << " alphaDense " << alphaDense << " phi " << phi << " " << gammaHat;
                    EXPECT_GT(blendedPressure(phi, gammaHat * 1.01, c), p) << "w " << w << " phi " << phi;
                    previous = p;
                }
            }
        }
}

TEST(DenseInertialBlend, AWeightAboveOneWouldBreakMonotonicityAndIsRefused)
{
    // Why w <= 1: with w = 4 and no dense term the pressure falls just above phiC
    // (d pHat / d pQS = 1 - 1/w ... < 0 at pQS = 0), so the inverse would not be unique.
    ModelConstants c = withDenseBlend(1.0, 0.0);
    c.denseBlend = 4.0;
    EXPECT_LT(blendedPressure(c.phiC + 1e-6, 1e-3, c), blendedPressure(c.phiC, 1e-3, c));
    EXPECT_THROW(validate(c), InvalidParameter);
    try
    {
        validate(c);
    }
    catch (const InvalidParameter& e)
    {
        EXPECT_EQ(e.name(), "denseBlend");
        EXPECT_EQ(e.allowedRange(), "[0, 1]");
    }
}

TEST(DenseInertialBlend, ValidateChecksTheEntries)
{
    EXPECT_NO_THROW(validate(withDenseBlend(1.0)));
    EXPECT_NO_THROW(validate(withDenseBlend(0.0, 0.0)));
    EXPECT_THROW(validate(withDenseBlend(-0.1)), InvalidParameter);
    EXPECT_THROW(validate(withDenseBlend(1.0, -1.0)), InvalidParameter);
    ModelConstants both = withDenseBlend(1.0);
    both.blendExponent = 2.0;
    EXPECT_THROW(validate(both), InvalidParameter);
}

TEST(DenseInertialBlend, RateExponentMatchesFiniteDifferences)
{
    const ModelConstants c = withDenseBlend(1.0, 2.0);
    for (double phi : {0.57, 0.587, 0.59, 0.60, 0.63})
        for (double gammaHat : {1e-7, 1e-5, 1e-3, 1e-1, 1.0})
            EXPECT_NEAR(pressureRateExponent(phi, gammaHat, c), pressureLogSlope(phi, gammaHat, c), 1e-6)
                << "phi " << phi << " gammaHat " << gammaHat;
}

TEST(DenseInertialBlend, WeightsSumToOne)
{
    const ModelConstants c = withDenseBlend(1.0, 2.0);
    for (double phi : {0.59, 0.6, 0.65})
        for (double gammaHat : {1e-6, 1e-2, 1.0})
        {
            const RegimeWeights w = regimeWeights(phi, gammaHat, c);
            EXPECT_NEAR(w.quasiStatic + w.intermediate + w.inertial, 1.0, 1e-14);
            EXPECT_GT(w.inertial, 0.0);
        }
    EXPECT_GT(regimeWeights(0.6, 1e-6, c).quasiStatic, 0.99);
}

TEST(DenseInertialBlend, InverseRoundTrips)
{
    for (double w : {0.25, 1.0})
        for (double alphaDense : {0.0, 2.0, 30.0})
        {
            const ModelConstants c = withDenseBlend(w, alphaDense);
            for (double dphi = -0.1; dphi <= 0.08; dphi += 0.0025)
                for (double logRate = -8.0; logRate <= 0.0; logRate += 0.5)
                {
                    const double phi = c.phiC + dphi, gammaHat = std::pow(10.0, logRate);
                    const double pHat = blendedPressure(phi, gammaHat, c);
                    const double back = volumeFraction(pHat, gammaHat, c);
                    EXPECT_NEAR(blendedPressure(back, gammaHat, c), pHat, 1e-12 * pHat) << "w " << w << " phi " << phi;
                    if (dphi < 0.0 || regimeWeights(phi, gammaHat, c).quasiStatic > 1e-4)
                        EXPECT_NEAR(back, phi, 1e-9) << "w " << w << " phi " << phi << " gammaHat " << gammaHat;
                }
            EXPECT_DOUBLE_EQ(volumeFraction(0.0, 0.0, c), c.phiC);
            EXPECT_NEAR(volumeFraction(1e-2, 0.0, c), c.phiC + std::pow(1e-2 / c.alphaQS, 1.5), 1e-15);  // at rest: pQS alone
        }
}

TEST(DenseInertialBlend, NoFloatingPointTrapAtRestAtPhiC)
{
    for (double w : {0.5, 1.0}) expectNoFloatingPointTrap(withDenseBlend(w), "w " + std::to_string(w));
}
