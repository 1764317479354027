#include "localRheology.hpp"

#include "dimensionlessGroups.hpp"
#include "invalidParameter.hpp"
#include "stressRatioLaw.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <random>
#include <string>

using namespace granular;

namespace
{
const Material glassBeads{1e-3, 2500.0, 7e7};
const ModelConstants mu05 = tableII(0.5);
const Regularisation regularisation{1e-6, 0.0, 10.0};
}  // namespace

TEST(LocalRheology, ViscosityIsEtaPOverRhoGammaDot)
{
    const double gammaDot = 20.0, p = 400.0, rho = 1500.0;
    const double eta = stressRatio(inertialNumber(gammaDot, p, glassBeads),
                                   dimensionlessShearRate(gammaDot, glassBeads), mu05);
    EXPECT_NEAR(kinematicViscosity(gammaDot, p, rho, glassBeads, mu05, regularisation), eta * p / (rho * gammaDot),
                1e-15);
}

TEST(LocalRheology, RegularisationBoundsTheViscosity)
{
    EXPECT_EQ(kinematicViscosity(0.0, 400.0, 1500.0, glassBeads, mu05, regularisation), regularisation.nuMax);
    EXPECT_EQ(kinematicViscosity(10.0, 0.0, 1500.0, glassBeads, mu05, regularisation), regularisation.nuMin);
    EXPECT_EQ(kinematicViscosity(10.0, -50.0, 1500.0, glassBeads, mu05, regularisation), regularisation.nuMin);
    const Regularisation floor{1e-6, 1e-3, 10.0};
    EXPECT_EQ(kinematicViscosity(1e4, 1e-3, 1500.0, glassBeads, mu05, floor), floor.nuMin);
}

TEST(LocalRheology, PressureFloorHoldsAStaticZoneAtTheCap)
{
    // A static zone whose solved pressure went negative: without the floor the
    // law gives it no viscosity, with it the viscosity of the floor pressure.
    Regularisation floored = regularisation;
    floored.pressureMin = 15.0;
    const double rho = 1500.0;
    EXPECT_EQ(kinematicViscosity(1e-3, -500.0, rho, glassBeads, mu05, regularisation), regularisation.nuMin);
    EXPECT_EQ(kinematicViscosity(1e-3, -500.0, rho, glassBeads, mu05, floored),
              kinematicViscosity(1e-3, 15.0, rho, glassBeads, mu05, regularisation));
    EXPECT_EQ(kinematicViscosity(1e-7, -500.0, rho, glassBeads, mu05, floored), floored.nuMax);
    // Above the floor nothing changes, bit for bit.
    for (double p : {15.0, 15.000001, 400.0, 1e5})
        EXPECT_EQ(kinematicViscosity(5.0, p, rho, glassBeads, mu05, floored),
                  kinematicViscosity(5.0, p, rho, glassBeads, mu05, regularisation));
    EXPECT_EQ(shearRateAtViscosityCap(-500.0, rho, glassBeads, mu05, floored),
              shearRateAtViscosityCap(15.0, rho, glassBeads, mu05, regularisation));
    Regularisation negative = regularisation;
    negative.pressureMin = -1.0;
    try {
        validate(negative);
        FAIL() << "a negative pMin was accepted";
    } catch (const InvalidParameter& e) {
        EXPECT_NE(std::string(e.what()).find("pMin"), std::string::npos) << e.what();
    }
}

TEST(LocalRheology, ViscosityFiniteOverExtremeInputs)
{
    // Dense random sample of valid inputs, log-uniform over the extremes:
    // gammaDot 1e-12..1e4 1/s, p 0..1e7 Pa, for every tabulated friction and with softness off.
    std::mt19937_64 random(12345);
    std::uniform_real_distribution<double> logRate(-12.0, 4.0), logPressure(-12.0, 7.0);
    for (double mu : {0.0, 0.1, 0.3, 0.5, 1.0})
    {
        for (double alpha2 : {0.2, 0.0})
        {
            ModelConstants c = tableII(mu);
            c.alpha2 = alpha2;
            for (int i = 0; i < 20000; ++i)
            {
                const double gammaDot = i % 97 == 0 ? 0.0 : std::pow(10.0, logRate(random));
                const double p = i % 89 == 0 ? 0.0 : std::pow(10.0, logPressure(random));
                const double nu = kinematicViscosity(gammaDot, p, 1500.0, glassBeads, c, regularisation);
                ASSERT_TRUE(std::isfinite(nu)) << gammaDot << " " << p;
                ASSERT_GE(nu, regularisation.nuMin);
                ASSERT_LE(nu, regularisation.nuMax);
                const LocalState s = localState(gammaDot, p, glassBeads, c);
                ASSERT_TRUE(std::isfinite(s.eta) && std::isfinite(s.phi) && std::isfinite(s.gammaHat)) << gammaDot << " " << p;
            }
        }
    }
}

TEST(LocalRheology, StateInfersTheSolidFraction)
{
    const LocalState s = localState(50.0, 300.0, glassBeads, mu05);
    EXPECT_NEAR(blendedPressure(s.phi, s.gammaHat, mu05), s.pHat, 1e-12 * s.pHat);
    EXPECT_LT(s.phi, mu05.phiC);  // a glass-bead flow at I ~ 0.1 is below jamming
    EXPECT_EQ(s.regime, Regime::inertial);
}

TEST(LocalRheology, ViscosityCapIsReachedAtItsShearRate)
{
    for (double p : {10.0, 1e3, 1e5})
    {
        const double cap = shearRateAtViscosityCap(p, 1500.0, glassBeads, mu05, regularisation);
        ASSERT_GT(cap, regularisation.gammaDotMin);
        EXPECT_EQ(kinematicViscosity(0.999 * cap, p, 1500.0, glassBeads, mu05, regularisation), regularisation.nuMax);
        EXPECT_LT(kinematicViscosity(1.001 * cap, p, 1500.0, glassBeads, mu05, regularisation), regularisation.nuMax);
        EXPECT_NEAR(kinematicViscosity(1.000001 * cap, p, 1500.0, glassBeads, mu05, regularisation),
                    regularisation.nuMax, 1e-5 * regularisation.nuMax);
    }
    EXPECT_EQ(shearRateAtViscosityCap(0.0, 1500.0, glassBeads, mu05, regularisation), 0.0);
}

TEST(LocalRheology, RejectsInvalidRegularisation)
{
    EXPECT_THROW(validate(Regularisation{0.0, 0.0, 1.0}), InvalidParameter);
    EXPECT_THROW(validate(Regularisation{1e-6, 2.0, 1.0}), InvalidParameter);
    EXPECT_NO_THROW(validate(regularisation));
}

TEST(LocalRheology, WellPosedViscosityUsesTheWellPosedStressRatio)
{
    const WellPosedForm form = wellPosedForm(mu05);
    const double rho = 1500.0;
    for (double gammaDot : {1e-3, 1.0, 20.0})  // creeping (I below the joint) to flowing
    {
        const double p = 400.0;
        const double I = inertialNumber(gammaDot, p, glassBeads);
        const double eta = stressRatioWellPosed(I, dimensionlessPressure(p, glassBeads), mu05, form);
        const Regularisation uncapped{1e-9, 0.0, 1e12};
        EXPECT_NEAR(kinematicViscosity(gammaDot, p, rho, glassBeads, mu05, uncapped, &form), eta * p / (rho * gammaDot),
                    1e-12 * eta * p / (rho * gammaDot));
        EXPECT_LE(kinematicViscosity(gammaDot, p, rho, glassBeads, mu05, uncapped, &form),
                  kinematicViscosity(gammaDot, p, rho, glassBeads, mu05, uncapped));  // no yield stress: never above
    }
    for (double p : {1.0, 1e3, 1e6})
    {
        for (double gammaDot : {0.0, 1e-12, 1e-3, 1e3, 1e6})
        {
            const double nu = kinematicViscosity(gammaDot, p, rho, glassBeads, mu05, regularisation, &form);
            EXPECT_TRUE(std::isfinite(nu));
            EXPECT_GE(nu, regularisation.nuMin);
            EXPECT_LE(nu, regularisation.nuMax);
        }
    }
}

TEST(LocalRheology, NoFloatingPointTrapAtVanishingPressure)
{
    // OpenFOAM runs with FOAM_SIGFPE: a division by zero, an invalid
    // operation or an overflow kills the solver. A pressure so small that
    // p/rhoS underflows (a relaxed pressure decaying in the air above the
    // grains) once divided by sqrt(p/rhoS) = 0 inside the inertial number.
    const WellPosedForm form = wellPosedForm(mu05);
    for (const WellPosedForm* wellPosed : {static_cast<const WellPosedForm*>(nullptr), &form})
    {
        for (double p : {4.9e-324, 1e-310, 1e-300, 1e-200, 1e-100, 1e-30})
        {
            for (double gammaDot : {0.0, 1e-6, 1.0, 1e4})
            {
                std::feclearexcept(FE_ALL_EXCEPT);
                const double nu = kinematicViscosity(gammaDot, p, 1500.0, glassBeads, mu05, regularisation, wellPosed);
                const int raised = std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
                EXPECT_EQ(raised, 0) << "p = " << p << ", gammaDot = " << gammaDot
                                     << (wellPosed ? ", wellPosed" : ", paper");
                EXPECT_TRUE(nu >= regularisation.nuMin && nu <= regularisation.nuMax) << p << " " << gammaDot;
            }
        }
    }
}
