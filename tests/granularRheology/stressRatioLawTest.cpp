#include "stressRatioLaw.hpp"

#include "invalidParameter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace granular;

namespace
{
const ModelConstants mu05 = tableII(0.5);

ModelConstants hardOnly(ModelConstants c)
{
    c.alpha2 = 0.0;
    return c;
}
}  // namespace

TEST(StressRatioLaw, HandComputedValues)
{
    // 0.382 + 0.37/((0.32/0.1)^1.5 + 1) and 0.2/((0.1/1e-3)^1 + 1), evaluated independently.
    EXPECT_NEAR(etaHard(0.1, mu05), 0.4370240363978784, 1e-15);
    EXPECT_NEAR(etaSoft(1e-3, mu05), 0.0019801980198019802, 1e-16);
    EXPECT_NEAR(stressRatio(0.1, 1e-3, mu05), 0.4370240363978784 - 0.0019801980198019802, 1e-15);
}

TEST(StressRatioLaw, LimitsAreRegular)
{
    EXPECT_EQ(etaHard(0.0, mu05), mu05.etaS);
    EXPECT_DOUBLE_EQ(etaHard(std::numeric_limits<double>::infinity(), mu05), mu05.etaS + mu05.alpha1);
    EXPECT_DOUBLE_EQ(etaHard(1e300, mu05), mu05.etaS + mu05.alpha1);
    EXPECT_EQ(etaSoft(0.0, mu05), 0.0);
    EXPECT_DOUBLE_EQ(etaSoft(1e300, mu05), mu05.alpha2);
}

TEST(StressRatioLaw, LogSlopesMatchFiniteDifferences)
{
    for (double x : {1e-6, 1e-3, 0.1, 0.32, 3.0})
    {
        const double h = 1e-5;
        const double hardFd = (etaHard(x * std::exp(h), mu05) - etaHard(x * std::exp(-h), mu05)) / (2 * h);
        const double softFd = (etaSoft(x * std::exp(h), mu05) - etaSoft(x * std::exp(-h), mu05)) / (2 * h);
        EXPECT_NEAR(etaHardLogSlope(x, mu05), hardFd, 1e-8 + 1e-6 * std::fabs(hardFd));
        EXPECT_NEAR(etaSoftLogSlope(x, mu05), softFd, 1e-8 + 1e-6 * std::fabs(softFd));
    }
}

TEST(StressRatioLaw, SolveInertialNumberInvertsTheLaw)
{
    for (double pHat : {0.0, 1e-8, 1e-5, 1e-3})
    {
        const std::vector<Interval> weakening = rateWeakeningIntervals(pHat, mu05);
        const double branchStart = weakening.empty() ? 0.0 : weakening[0].upper;
        for (double I : {1e-4, 1e-2, 0.1, 0.5, 1.0})
        {
            if (I <= branchStart) continue;
            const double eta = stressRatio(I, std::sqrt(pHat) * I, mu05);
            const InertialNumberSolution s = solveInertialNumber(eta, pHat, mu05);
            ASSERT_TRUE(s.flowing);
            EXPECT_NEAR(s.inertialNumber, I, 1e-9 * I) << "pHat " << pHat;
        }
    }
}

TEST(StressRatioLaw, SolveInertialNumberReportsStaticAndOverload)
{
    EXPECT_FALSE(solveInertialNumber(0.9 * mu05.etaS, 1e-6, mu05).flowing);
    EXPECT_FALSE(solveInertialNumber(mu05.etaS, 0.0, mu05).flowing);
    EXPECT_TRUE(std::isinf(solveInertialNumber(mu05.etaS + mu05.alpha1, 0.0, mu05).inertialNumber));
    EXPECT_TRUE(std::isinf(solveInertialNumber(1.0, 1e-6, mu05).inertialNumber));
}

TEST(StressRatioLaw, RateWeakeningBranchAtLowRatesWithSoftness)
{
    // For small I the rate slope is alpha1 beta1 (I/I0)^beta1 - alpha2 beta2 sqrt(pHat) I/gammaHat0,
    // so the branch ends near I* = (alpha2 beta2 sqrt(pHat) I0^beta1 / (gammaHat0 alpha1 beta1))^(1/(beta1-1)).
    for (double pHat : {1e-8, 1e-6})
    {
        const std::vector<Interval> weakening = rateWeakeningIntervals(pHat, mu05);
        ASSERT_FALSE(weakening.empty());
        const double iStar = weakening[0].upper;
        const double expected = std::pow(mu05.alpha2 * mu05.beta2 * std::sqrt(pHat) * std::pow(mu05.I0, mu05.beta1)
                                             / (mu05.gammaHat0 * mu05.alpha1 * mu05.beta1),
                                         1.0 / (mu05.beta1 - 1.0));
        EXPECT_NEAR(iStar, expected, 1e-2 * expected) << "pHat " << pHat;
        EXPECT_LT(stressRatioRateSlope(0.5 * iStar, pHat, mu05), 0.0);
        EXPECT_GT(stressRatioRateSlope(2.0 * iStar, pHat, mu05), 0.0);
        EXPECT_GT(stressRatio(0.5 * iStar, std::sqrt(pHat) * 0.5 * iStar, mu05),
                  stressRatio(iStar, std::sqrt(pHat) * iStar, mu05));  // eta falls as the rate rises
    }
}

TEST(StressRatioLaw, HardParticleLawIsNeverRateWeakening)
{
    EXPECT_TRUE(rateWeakeningIntervals(1e-4, hardOnly(mu05)).empty());
    EXPECT_TRUE(rateWeakeningIntervals(0.0, mu05).empty());
}

TEST(StressRatioLaw, BarkerWellPosedRangeOfJopLaw)
{
    // Jop et al. form: mu_s = 0.382, mu_d = 0.643, I0 = 0.279, i.e. beta1 = 1.
    // Barker et al. (2015) find it well posed for about 0.019 < I < 0.85.
    ModelConstants jop = mu05;
    jop.etaS = 0.382;
    jop.alpha1 = 0.643 - 0.382;
    jop.I0 = 0.279;
    jop.beta1 = 1.0;
    const Interval range = wellPosedRange(jop);
    EXPECT_NEAR(range.lower, 0.0194, 0.001);
    EXPECT_NEAR(range.upper, 0.851, 0.005);
    EXPECT_GT(barkerCoefficient(0.01, jop), 0.0);
    EXPECT_LT(barkerCoefficient(0.1, jop), 0.0);
    EXPECT_GT(barkerCoefficient(2.0, jop), 0.0);
}

TEST(StressRatioLaw, RejectsInvalidArguments)
{
    EXPECT_THROW(etaHard(-1.0, mu05), InvalidParameter);
    EXPECT_THROW(etaSoft(-1.0, mu05), InvalidParameter);
    EXPECT_THROW(rateWeakeningIntervals(-1.0, mu05), InvalidParameter);
    EXPECT_THROW(solveInertialNumber(std::nan(""), 1e-6, mu05), InvalidParameter);
}
