// layerFlow::channel against hand calculations: the plug width from the
// force balance and, for the hard-particle law, the closed-form inverse of
// eta_hard(I) = etaS + alpha1 / ((I0/I)^beta1 + 1):
//     I(eta) = I0 (x / (1 - x))^(1/beta1),  x = (eta - etaS) / alpha1.
// With beta1 = 1 the centreline velocity integrates in closed form too.
#include "layerFlow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace granular;

namespace
{
// Glass beads as in the OpenFOAM plug channel; the paper's Table II at mu = 0.5
// typed in (etaS 0.382, alpha1 0.37, I0 0.32, beta1 1.5), softness off.
const Material beads{1e-3, 2500.0, 7e7};
constexpr double etaS = 0.382, alpha1 = 0.37, I0 = 0.32;
constexpr double H = 0.01, p0 = 1000.0, rho = 1500.0;
constexpr double f = 1.5 * etaS * p0 / (rho * 0.5 * H);  // wall stress ratio 1.5 etaS

ModelConstants hardLaw(double beta1)
{
    ModelConstants c;
    c.phiC = 0.587;
    c.etaS = etaS;
    c.alphaQS = 0.20;
    c.alpha1 = alpha1;
    c.I0 = I0;
    c.beta1 = beta1;
    c.alpha2 = 0.0;
    return c;
}

// Shear rate per unit inertial number: gammaDot = I sqrt(p/rhoS)/d.
const double rateScale = std::sqrt(p0 / beads.solidDensity) / beads.diameter;
}  // namespace

TEST(LayerFlowChannel, PlugWidthFromTheForceBalance)
{
    const int points = 4001;
    const layerFlow::Profile profile = layerFlow::channel({H, p0, f, rho}, points, beads, hardLaw(1.5));
    ASSERT_EQ(profile.z.size(), static_cast<std::size_t>(points));
    EXPECT_DOUBLE_EQ(profile.z.front(), 0.0);
    EXPECT_DOUBLE_EQ(profile.z.back(), 0.5 * H);

    // tau/p = etaS at H/2 - z = etaS p0/(rho f) = (H/2)/1.5 = H/3, i.e. at
    // z = H/6: the plug |z - H/2| < H/3 is 2H/3 wide.
    const double yieldZ = 0.5 * H - etaS * p0 / (rho * f);
    EXPECT_NEAR(yieldZ, H / 6.0, 1e-15);
    EXPECT_NEAR(H - 2.0 * yieldZ, 2.0 * H / 3.0, 1e-15);
    const double dz = 0.5 * H / (points - 1);
    for (std::size_t i = 0; i < profile.z.size(); ++i)
    {
        const double z = profile.z[i];
        EXPECT_NEAR(profile.stressRatio[i], rho * f * (0.5 * H - z) / p0, 1e-12);
        EXPECT_DOUBLE_EQ(profile.pressure[i], p0);
        if (z < yieldZ - dz)
        {
            EXPECT_GT(profile.shearRate[i], 0.0) << "z = " << z;
        }
        if (z > yieldZ + dz)
        {
            EXPECT_EQ(profile.shearRate[i], 0.0) << "z = " << z;
            EXPECT_EQ(profile.velocity[i], profile.velocity.back()) << "plug moves rigidly, z = " << z;
        }
    }
}

TEST(LayerFlowChannel, WallShearRateFromTheClosedFormInverse)
{
    const layerFlow::Profile profile = layerFlow::channel({H, p0, f, rho}, 1001, beads, hardLaw(1.5));
    // Wall: eta = 1.5 etaS = 0.573, x = 0.191/0.37, I = 0.32 (x/(1-x))^(2/3).
    const double x = 0.5 * etaS / alpha1;
    const double wallI = I0 * std::pow(x / (1.0 - x), 1.0 / 1.5);
    EXPECT_NEAR(profile.stressRatio[0], 0.573, 1e-12);
    EXPECT_NEAR(profile.inertialNumber[0], wallI, 1e-10 * wallI);
    EXPECT_NEAR(profile.shearRate[0], wallI * rateScale, 1e-10 * wallI * rateScale);
    EXPECT_NEAR(profile.shearStressTop, 0.0, 1e-12);  // tau = 0 on the centreline
}

TEST(LayerFlowChannel, CentrelineVelocityInClosedFormForBeta1One)
{
    // beta1 = 1: gammaDot = rateScale I0 x/(1-x), x = (eta - etaS)/alpha1 and
    // eta = rho f (H/2 - z)/p0 is linear in z, dz = -p0/(rho f) deta, so
    //     u(H/2) = rateScale I0 alpha1 p0/(rho f) (-ln(1 - X) - X),
    // X = (eta_wall - etaS)/alpha1.
    const double X = 0.5 * etaS / alpha1;
    const double expected = rateScale * I0 * alpha1 * p0 / (rho * f) * (-std::log(1.0 - X) - X);
    const layerFlow::Profile profile = layerFlow::channel({H, p0, f, rho}, 20001, beads, hardLaw(1.0));
    EXPECT_NEAR(profile.velocity.back(), expected, 1e-6 * expected);
    EXPECT_EQ(profile.velocity.front(), 0.0);
}

TEST(LayerFlowChannel, WellPosedFormCreepsInThePlug)
{
    // The well-posed form has no yield stress: where the paper's law is
    // static (tau/p < etaS) it shears, slowly, so the centre moves faster.
    const ModelConstants c = hardLaw(1.5);
    const WellPosedForm form = wellPosedForm(c);
    const int points = 2001;
    const layerFlow::Profile creeping = layerFlow::channel({H, p0, f, rho}, points, beads, c, &form);
    const layerFlow::Profile plug = layerFlow::channel({H, p0, f, rho}, points, beads, c);
    const double creepZ = 0.5 * H - 0.9 * etaS * p0 / (rho * f);  // tau/p = 0.9 etaS
    const std::size_t i = static_cast<std::size_t>(std::ceil(creepZ / (0.5 * H) * (points - 1)));
    EXPECT_LT(creeping.stressRatio[i], etaS);
    EXPECT_EQ(plug.shearRate[i], 0.0);
    EXPECT_GT(creeping.shearRate[i], 0.0);
    EXPECT_GT(creeping.velocity.back(), plug.velocity.back());
    EXPECT_EQ(creeping.shearRate.back(), 0.0);  // tau = 0 on the centreline
}

TEST(LayerFlowChannel, RejectsWhatTheLawCannotCarry)
{
    // Wall stress ratio above etaS + alpha1 = 0.752: no steady flow.
    const double tooStrong = 0.8 * p0 / (rho * 0.5 * H);
    EXPECT_THROW(layerFlow::channel({H, p0, tooStrong, rho}, 101, beads, hardLaw(1.5)), std::domain_error);
    EXPECT_ANY_THROW(layerFlow::channel({H, 0.0, f, rho}, 101, beads, hardLaw(1.5)));
    EXPECT_ANY_THROW(layerFlow::channel({H, p0, f, rho}, 2, beads, hardLaw(1.5)));
}

TEST(LayerFlowChannel, CapBelowTheLawsViscosityGivesPoiseuille)
{
    // With nuMax far below the law's viscosity everywhere (the law's least,
    // at the wall, is ~0.6 p0/(rho gammaDot_wall) ~ 1e-2 m2/s here), the
    // capped channel is Newtonian: u(z) = f z (H - z) / (2 nuMax).
    const double nuMax = 1e-6;
    layerFlow::Channel capped{H, p0, f, rho};
    capped.nuMax = nuMax;
    const layerFlow::Profile profile = layerFlow::channel(capped, 2001, beads, hardLaw(1.5));
    for (std::size_t i = 0; i < profile.z.size(); i += 100)
    {
        const double z = profile.z[i], expected = f * z * (H - z) / (2.0 * nuMax);
        EXPECT_NEAR(profile.velocity[i], expected, 1e-6 * f * H * H / nuMax) << "z = " << z;
        EXPECT_NEAR(profile.shearRate[i], f * (0.5 * H - z) / nuMax, 1e-9 * f * H / nuMax) << "z = " << z;
    }
}

TEST(LayerFlowChannel, CapMovesThePlugButNotTheWallLayer)
{
    // nuMax between the two: the sheared wall layer keeps the law's rate,
    // the plug (tau/p < etaS, the law static) shears at tau/(rho nuMax).
    const double nuMax = 1.0;
    const int points = 4001;
    layerFlow::Channel capped{H, p0, f, rho};
    capped.nuMax = nuMax;
    const layerFlow::Profile law = layerFlow::channel({H, p0, f, rho}, points, beads, hardLaw(1.5));
    const layerFlow::Profile profile = layerFlow::channel(capped, points, beads, hardLaw(1.5));
    EXPECT_DOUBLE_EQ(profile.shearRate[0], law.shearRate[0]);
    const double plugZ = 0.5 * H - 0.5 * etaS * p0 / (rho * f);  // tau/p = etaS/2
    const std::size_t i = static_cast<std::size_t>(std::ceil(plugZ / (0.5 * H) * (points - 1)));
    EXPECT_EQ(law.shearRate[i], 0.0);
    EXPECT_NEAR(profile.shearRate[i], f * (0.5 * H - profile.z[i]) / nuMax, 1e-12);
    // The plug's extra speed: the Newtonian integral of f (H/2 - z)/nuMax
    // over the plug, f (H/3)^2 / (2 nuMax), on top of the law's centre speed.
    const double plugHalf = etaS * p0 / (rho * f);
    EXPECT_NEAR(profile.velocity.back() - law.velocity.back(), f * plugHalf * plugHalf / (2.0 * nuMax),
                1e-3 * f * plugHalf * plugHalf / (2.0 * nuMax));
    layerFlow::Channel invalid = capped;
    invalid.nuMax = 0.0;
    EXPECT_ANY_THROW(layerFlow::channel(invalid, 101, beads, hardLaw(1.5)));
}

TEST(LayerFlowChannel, HarmonicCapPutsTheLawAndTheCapInSeries)
{
    // capForm harmonic: 1/tau = 1/tau_law(gammaDot) + 1/(rho nuMax gammaDot)
    // at every z, tau_law = p0 (etaS + alpha1 / ((I0/I)^beta1 + 1)) typed in here.
    const double nuMax = 1.0;
    const int points = 4001;
    layerFlow::Channel capped{H, p0, f, rho};
    capped.nuMax = nuMax;
    capped.capForm = CapForm::harmonic;
    const layerFlow::Profile profile = layerFlow::channel(capped, points, beads, hardLaw(1.5));
    auto lawStress = [](double gammaDot)
    {
        const double I = gammaDot / rateScale;
        return p0 * (etaS + alpha1 / (std::pow(I0 / I, 1.5) + 1.0));
    };
    for (std::size_t i = 0; i + 1 < profile.z.size(); i += 250)
    {
        const double tau = rho * f * (0.5 * H - profile.z[i]), gammaDot = profile.shearRate[i];
        const double series = 1.0 / (1.0 / lawStress(gammaDot) + 1.0 / (rho * nuMax * gammaDot));
        EXPECT_NEAR(series, tau, 1e-9 * tau) << "z = " << profile.z[i];
    }
    // In the plug (tau/p < etaS) the law's stress is etaS p0 to within ~1e-5 at
    // these creeping rates, so gammaDot = tau / (rho nuMax (1 - tau / (etaS p0))):
    // twice the hard cap's creep where tau/p = etaS/2.
    const double plugZ = 0.5 * H - 0.5 * etaS * p0 / (rho * f);
    const std::size_t i = static_cast<std::size_t>(std::ceil(plugZ / (0.5 * H) * (points - 1)));
    const double tau = rho * f * (0.5 * H - profile.z[i]);
    EXPECT_NEAR(profile.shearRate[i], tau / (rho * nuMax * (1.0 - tau / (etaS * p0))), 1e-3 * profile.shearRate[i]);
    // Faster than the hard cap everywhere (the series carries less than either branch).
    layerFlow::Channel hard = capped;
    hard.capForm = CapForm::hard;
    const layerFlow::Profile hardProfile = layerFlow::channel(hard, points, beads, hardLaw(1.5));
    for (std::size_t j = 0; j + 1 < profile.z.size(); j += 100)
        EXPECT_GT(profile.shearRate[j], hardProfile.shearRate[j]) << "z = " << profile.z[j];
}
