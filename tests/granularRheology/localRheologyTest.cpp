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
const Regularisation harmonic{1e-6, 0.0, 10.0, 0.0, CapForm::harmonic};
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
                for (const Regularisation& r : {regularisation, harmonic})
                {
                    const double nu = kinematicViscosity(gammaDot, p, 1500.0, glassBeads, c, r);
                    ASSERT_TRUE(std::isfinite(nu)) << gammaDot << " " << p;
                    ASSERT_GE(nu, r.nuMin);
                    ASSERT_LE(nu, r.nuMax);
                }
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
                for (const Regularisation& r : {regularisation, harmonic})
                {
                    std::feclearexcept(FE_ALL_EXCEPT);
                    const double nu = kinematicViscosity(gammaDot, p, 1500.0, glassBeads, mu05, r, wellPosed);
                    const int raised = std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
                    EXPECT_EQ(raised, 0) << "p = " << p << ", gammaDot = " << gammaDot
                                         << (wellPosed ? ", wellPosed" : ", paper")
                                         << (r.capForm == CapForm::harmonic ? ", harmonic cap" : ", hard cap");
                    EXPECT_TRUE(nu >= r.nuMin && nu <= r.nuMax) << p << " " << gammaDot;
                }
            }
        }
    }
}

TEST(LocalRheology, CappedShearStressByHand)
{
    EXPECT_EQ(cappedShearStress(2.0, 3.0, CapForm::hard), 2.0);
    EXPECT_EQ(cappedShearStress(3.0, 2.0, CapForm::hard), 2.0);
    EXPECT_DOUBLE_EQ(cappedShearStress(2.0, 3.0, CapForm::harmonic), 1.2);  // 1/(1/2 + 1/3)
    EXPECT_DOUBLE_EQ(cappedShearStress(1.0, 1.0, CapForm::harmonic), 0.5);
    EXPECT_EQ(cappedShearStress(0.0, 0.0, CapForm::harmonic), 0.0);
    EXPECT_EQ(cappedShearStress(0.0, 5.0, CapForm::harmonic), 0.0);
    std::feclearexcept(FE_ALL_EXCEPT);
    EXPECT_DOUBLE_EQ(cappedShearStress(1e308, 1e308, CapForm::harmonic), 5e307);  // no overflow in the sum's use
    EXPECT_EQ(std::fetestexcept(FE_DIVBYZERO | FE_INVALID), 0);
}

TEST(LocalRheology, HarmonicCapIsTheLawAndTheCapInSeries)
{
    // nu = 1/(1/nu_law + 1/nuMax) against the law's own viscosity (uncapped).
    const Regularisation uncapped{1e-6, 0.0, 1e300};
    const WellPosedForm form = wellPosedForm(mu05);
    const double rho = 1500.0;
    for (const WellPosedForm* wellPosed : {static_cast<const WellPosedForm*>(nullptr), &form})
    {
        for (double p : {10.0, 1e3, 1e5})
        {
            for (double gammaDot : {1e-5, 1e-2, 1.0, 50.0})
            {
                const double law = kinematicViscosity(gammaDot, p, rho, glassBeads, mu05, uncapped, wellPosed);
                const double expected = 1.0 / (1.0 / law + 1.0 / harmonic.nuMax);
                EXPECT_NEAR(kinematicViscosity(gammaDot, p, rho, glassBeads, mu05, harmonic, wellPosed), expected,
                            1e-13 * expected) << p << " " << gammaDot;
            }
        }
    }
    // At the hard cap's crossover it gives half the cap.
    const double crossover = shearRateAtViscosityCap(1e3, rho, glassBeads, mu05, harmonic);
    EXPECT_NEAR(kinematicViscosity(crossover, 1e3, rho, glassBeads, mu05, harmonic), 0.5 * harmonic.nuMax,
                1e-9 * harmonic.nuMax);
}

TEST(LocalRheology, HarmonicCapHasNoKinkWhereTheHardCapHasOne)
{
    // The slope d ln tau / d ln gammaDot of the capped stress rho gammaDot nu
    // just below and just above the crossover: the hard cap jumps there from
    // 1 (Newtonian) to the law's slope (~0 in a static zone), the harmonic
    // cap changes it continuously.
    const WellPosedForm form = wellPosedForm(mu05);
    const double rho = 1500.0, p = 1e3;
    auto slope = [&](const Regularisation& r, double gammaDot)
    {
        const double h = 1e-6;
        auto tau = [&](double g) { return rho * g * kinematicViscosity(g, p, rho, glassBeads, mu05, r, &form); };
        return (std::log(tau(gammaDot * (1 + h))) - std::log(tau(gammaDot * (1 - h)))) / (std::log1p(h) - std::log1p(-h));
    };
    for (const Regularisation& r : {regularisation, harmonic})
    {
        const double crossover = shearRateAtViscosityCap(p, rho, glassBeads, mu05, r, &form);
        const double jump = std::fabs(slope(r, crossover * 1.0001) - slope(r, crossover * 0.9999));
        if (r.capForm == CapForm::hard) { EXPECT_GT(jump, 0.5); }
        else { EXPECT_LT(jump, 1e-3); }
    }
}

TEST(LocalRheology, HarmonicCapStressRisesWithShearRate)
{
    // Well-posed law: the capped stress rises with gammaDot at fixed p from
    // creep to flow, so a layer's shear rate is a unique function of tau.
    const WellPosedForm form = wellPosedForm(mu05);
    const double rho = 1500.0;
    for (double p : {1.0, 1e2, 1e4})
    {
        double previous = 0.0;
        for (double e = -8.0; e <= 4.0; e += 0.01)
        {
            const double gammaDot = std::pow(10.0, e);
            const double tau = rho * gammaDot * kinematicViscosity(gammaDot, p, rho, glassBeads, mu05, harmonic, &form);
            ASSERT_GT(tau, previous) << "p = " << p << ", gammaDot = " << gammaDot;
            previous = tau;
        }
    }
}
