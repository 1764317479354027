// normalStressRatio r: the continuum's p read as the gradient-direction normal
// stress, the law evaluated at p_mean = p / r (ContinuumPressure). Checked
// against problems worked out here without the option: a chute at r is the
// r = 1 chute of the mapped problem tan(theta') = r tan(theta) under the
// gravity g' that keeps tau and makes p' = p / r; the viscosity at r is
// eta(I(p/r), gammaHat) (p/r) / (rho gammaDot) with the groups typed in.
#include "layerFlow.hpp"

#include "dimensionlessGroups.hpp"
#include "invalidParameter.hpp"
#include "localRheology.hpp"
#include "pressureLaw.hpp"
#include "stressRatioLaw.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace granular;

namespace
{
// SI glass beads at the chute chain's scale; the paper's Table II at mu = 0.5.
const Material beads{1e-3, 2500.0, 7e7};
const ModelConstants mu05 = tableII(0.5);
constexpr double ratio = 1.05;  // sigma_zz / p_mean of the DEM in simple shear, about
constexpr double degrees = M_PI / 180.0;

layerFlow::Chute chuteAt(double angle, double gravity, double r)
{
    layerFlow::Chute c{0.02, angle, gravity, 1425.0};
    c.continuumPressure.normalStressRatio = r;
    return c;
}

double largestRelativeDifference(const std::vector<double>& a, const std::vector<double>& b)
{
    double scale = 0.0, largest = 0.0;
    for (double x : b) scale = std::max(scale, std::fabs(x));
    for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::fabs(a[i] - b[i]));
    return largest / scale;
}
}  // namespace

// tau = rho g sin(theta) (h - z) and sigma_zz = rho g cos(theta) (h - z); the
// law at p_mean = sigma_zz / r is the r = 1 law on an incline with
// tan(theta') = r tan(theta) and g' = g cos(theta) / (r cos(theta')):
// rho g' sin(theta') = rho g sin(theta), rho g' cos(theta') = rho g cos(theta) / r.
TEST(NormalStressRatio, ChuteIsTheMappedProblemAtRatioOne)
{
    const double theta = 24.0 * degrees, g = 9.81;
    const double mappedAngle = std::atan(ratio * std::tan(theta));
    const double mappedGravity = g * std::cos(theta) / (ratio * std::cos(mappedAngle));
    const int points = 2001;
    const WellPosedForm wellPosed = wellPosedForm(mu05);
    for (const WellPosedForm* form : {static_cast<const WellPosedForm*>(nullptr), &wellPosed})
    {
        const layerFlow::Profile withRatio = layerFlow::chute(chuteAt(theta, g, ratio), points, beads, mu05, form);
        const layerFlow::Profile mapped = layerFlow::chute(chuteAt(mappedAngle, mappedGravity, 1.0), points, beads, mu05, form);
        ASSERT_EQ(withRatio.z.size(), mapped.z.size());
        EXPECT_LT(largestRelativeDifference(withRatio.velocity, mapped.velocity), 1e-11);
        EXPECT_LT(largestRelativeDifference(withRatio.shearRate, mapped.shearRate), 1e-11);
        EXPECT_LT(largestRelativeDifference(withRatio.inertialNumber, mapped.inertialNumber), 1e-11);
        EXPECT_LT(largestRelativeDifference(withRatio.stressRatio, mapped.stressRatio), 1e-12);
        // The profile keeps the continuum's p (sigma_zz), r times the mapped problem's.
        for (std::size_t i = 0; i + 1 < mapped.z.size(); ++i)
            EXPECT_NEAR(withRatio.pressure[i], ratio * mapped.pressure[i], 1e-12 * withRatio.pressure[0]);
        EXPECT_NEAR(withRatio.stressRatio[points / 2], ratio * std::tan(theta), 1e-12);

        // Not a test of nothing: 5 % more stress ratio makes the layer much faster.
        const layerFlow::Profile plain = layerFlow::chute(chuteAt(theta, g, 1.0), points, beads, mu05, form);
        EXPECT_GT(withRatio.velocity.back(), 1.2 * plain.velocity.back());
    }
}

TEST(NormalStressRatio, ViscosityIsTheLawAtPOverR)
{
    const double gammaDot = 30.0, p = 250.0, rho = 1425.0;
    const Regularisation uncapped{1e-6, 0.0, 1e30};
    // By hand: p_mean = p / r, I = gammaDot d / sqrt(p_mean / rhoS),
    // gammaHat = gammaDot d / sqrt(k / (rhoS d)), pHat = p_mean d / k.
    const double pMean = p / ratio;
    const double I = gammaDot * 1e-3 / std::sqrt(pMean / 2500.0);
    const double gammaHat = gammaDot * 1e-3 / std::sqrt(7e7 / (2500.0 * 1e-3));
    const double pHat = pMean * 1e-3 / 7e7;
    const double eta = stressRatio(I, gammaHat, mu05);  // the paper's law, eta against the mean pressure
    const ContinuumPressure continuum{ratio};

    EXPECT_NEAR(kinematicViscosity(gammaDot, p, rho, beads, mu05, uncapped, nullptr, continuum),
                eta * pMean / (rho * gammaDot), 1e-14 * eta * pMean / (rho * gammaDot));
    const LocalState s = localState(gammaDot, p, beads, mu05, nullptr, continuum);
    EXPECT_NEAR(s.inertialNumber, I, 1e-14 * I);
    EXPECT_NEAR(s.pHat, pHat, 1e-14 * pHat);
    EXPECT_NEAR(s.eta, eta, 1e-14);
    EXPECT_NEAR(s.phi, volumeFraction(pHat, gammaHat, mu05), 1e-12);  // the solid fraction of p / r
    EXPECT_LT(s.phi, localState(gammaDot, p, beads, mu05).phi);         // less pressure: looser

    // The cap's shear rate is found on the same law: nu reaches nuMax there.
    const Regularisation capped{1e-6, 0.0, 0.05};
    const double cap = shearRateAtViscosityCap(p, rho, beads, mu05, capped, nullptr, continuum);
    EXPECT_EQ(kinematicViscosity(0.999 * cap, p, rho, beads, mu05, capped, nullptr, continuum), capped.nuMax);
    EXPECT_LT(kinematicViscosity(1.001 * cap, p, rho, beads, mu05, capped, nullptr, continuum), capped.nuMax);
    EXPECT_NEAR(cap, stressRatio(inertialNumber(cap, pMean, beads), dimensionlessShearRate(cap, beads), mu05) * pMean
                         / (rho * capped.nuMax),
                1e-12 * cap);
}

TEST(NormalStressRatio, RatioOneIsThePaperBitForBit)
{
    const Regularisation r{1e-6, 0.0, 10.0};
    const ContinuumPressure one{1.0};
    for (double p : {1e-3, 3.0, 250.0, 4e4})
        for (double gammaDot : {0.0, 1e-3, 2.0, 300.0})
        {
            EXPECT_EQ(kinematicViscosity(gammaDot, p, 1500.0, beads, mu05, r, nullptr, one),
                      kinematicViscosity(gammaDot, p, 1500.0, beads, mu05, r));
            EXPECT_EQ(localState(std::max(gammaDot, 1e-6), p, beads, mu05, nullptr, one).eta,
                      stressRatio(inertialNumber(std::max(gammaDot, 1e-6), p, beads),
                                  dimensionlessShearRate(std::max(gammaDot, 1e-6), beads),
                                  dimensionlessPressure(p, beads), mu05, nullptr));
        }
    EXPECT_EQ(ContinuumPressure{}.normalStressRatio, 1.0);
}

TEST(NormalStressRatio, RangeIsNamed)
{
    for (double r : {0.5, 0.0, -1.0, 2.0001, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()})
    {
        try
        {
            validate(ContinuumPressure{r});
            ADD_FAILURE() << "no error for r = " << r;
        }
        catch (const InvalidParameter& e)
        {
            EXPECT_EQ(e.name(), "normalStressRatio");
            EXPECT_NE(e.allowedRange().find("(0.5, 2]"), std::string::npos);
        }
    }
    EXPECT_NO_THROW(validate(ContinuumPressure{2.0}));
    EXPECT_NO_THROW(validate(ContinuumPressure{0.5001}));
    EXPECT_THROW(layerFlow::chute(chuteAt(24.0 * degrees, 9.81, 2.5), 101, beads, mu05), InvalidParameter);
}
