// Options of the pressure fit (issue 13). --weight-by-errors: the pressure law
// weighted by the states' own standard errors (data from known constants with
// a perturbed subset that carries large errors: weighted, the fit follows the
// precise states). --per-mu-rate-coefficients: alphaInt, alphaInert per mu.
#include "fitDataError.hpp"
#include "rheologyFit.hpp"
#include "syntheticData.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace granular;
using namespace granular::fit;

namespace
{
// Noiseless states of the paper's law at mu = 0.5; pHat x1.5 with a 100 %
// error below phiC - 0.01, a 0.1 % error elsewhere. The perturbation is the
// same factor at every rate, so the isochore slopes (and phiC) are unchanged.
DataSet perturbedWithErrors()
{
    test::SyntheticDesign design;
    design.noise = 0.0;
    DataSet data = test::syntheticStates(0.5, tableII(0.5), design);
    for (StateRow& row : data.rows)
    {
        const bool perturbed = row.phi < tableII(0.5).phiC - 0.01;
        if (perturbed) row.pHat *= 1.5;
        row.pHatErr = (perturbed ? 1.0 : 1e-3) * row.pHat;
    }
    return data;
}

// Noiseless states of constants a at mu = 0.1 and b at mu = 0.5 in one table,
// for the options that fit a constant per friction.
DataSet noiselessAtTwoFrictions(const ModelConstants& a, const ModelConstants& b)
{
    test::SyntheticDesign design;
    design.noise = 0.0;
    DataSet data = test::syntheticStates(0.1, a, design);
    const DataSet other = test::syntheticStates(0.5, b, design);
    data.rows.insert(data.rows.end(), other.rows.begin(), other.rows.end());
    return data;
}
}  // namespace

TEST(WeightedPressureFit, FollowsThePreciseStatesWhereTheUnweightedFitDoesNot)
{
    const DataSet data = perturbedWithErrors();
    RheologyFitSettings settings;
    const RheologyFit plain = fitRheology(data, settings);
    settings.pressure.weightByErrors = true;
    const RheologyFit weighted = fitRheology(data, settings);
    const ModelConstants truth = tableII(0.5);
    const ModelConstants& w = weighted.friction(0.5).constants;
    const ModelConstants& u = plain.friction(0.5).constants;
    EXPECT_NEAR(w.phiC, truth.phiC, 2e-4);
    // Weighted: the perturbed states weigh 1e-6 of the others.
    EXPECT_NEAR(w.alphaInert / truth.alphaInert, 1.0, 0.01);
    EXPECT_NEAR(w.alphaInt / truth.alphaInt, 1.0, 0.01);
    EXPECT_NEAR(w.alphaQS / truth.alphaQS, 1.0, 0.01);
    // Unweighted: a third of the states are 1.5x high, and they are the inertial ones.
    EXPECT_GT(u.alphaInert / truth.alphaInert, 1.1);
}

TEST(WeightedPressureFit, MissingErrorsNeedAFloor)
{
    test::SyntheticDesign design;
    design.noise = 0.0;
    const DataSet data = test::syntheticStates(0.5, tableII(0.5), design);  // no pHatErr
    RheologyFitSettings settings;
    settings.pressure.weightByErrors = true;
    try
    {
        fitRheology(data, settings);
        FAIL() << "states without pHatErr";
    }
    catch (const FitDataError& e)
    {
        EXPECT_NE(std::string(e.what()).find("--weight-by-errors"), std::string::npos) << e.what();
    }
    settings.pressure.errorFloor = 0.02;
    EXPECT_NEAR(fitRheology(data, settings).friction(0.5).constants.alphaInert, tableII(0.5).alphaInert, 1e-6);
}

TEST(PerFrictionRateCoefficients, RecoverDifferentValuesPerFrictionThatASharedFitCannot)
{
    ModelConstants a = tableII(0.1), b = tableII(0.5);
    a.alphaInert = 0.03;
    a.alphaInt = 0.11;
    b.alphaInert = 0.015;
    b.alphaInt = 0.08;
    const DataSet data = noiselessAtTwoFrictions(a, b);
    RheologyFitSettings settings;
    const RheologyFit shared = fitRheology(data, settings);
    settings.pressure.rateCoefficientsPerFriction = true;
    const RheologyFit perMu = fitRheology(data, settings);
    for (const ModelConstants* truth : {&a, &b})
    {
        const double mu = truth == &a ? 0.1 : 0.5;
        const ModelConstants& c = perMu.friction(mu).constants;
        EXPECT_NEAR(c.alphaInert / truth->alphaInert, 1.0, 0.01) << "mu = " << mu;
        EXPECT_NEAR(c.alphaInt / truth->alphaInt, 1.0, 0.01) << "mu = " << mu;
        EXPECT_TRUE(std::isfinite(perMu.friction(mu).errors.alphaInert));
    }
    // Shared: one alphaInert for both, between the two.
    EXPECT_DOUBLE_EQ(shared.friction(0.1).constants.alphaInert, shared.friction(0.5).constants.alphaInert);
    EXPECT_GT(std::fabs(shared.friction(0.5).constants.alphaInert / b.alphaInert - 1.0), 0.1);
}

// --pressure-law power-blend: blendExponent n of pHat = (pQS^n + pInt^n)^(1/n) above phiC.
TEST(PowerBlendPressureFit, RecoversTheBlendExponentAndTheOtherConstants)
{
    test::SyntheticDesign design;
    design.noise = 0.0;
    ModelConstants truth = tableII(0.5);
    truth.blendExponent = 2.5;
    truth.alphaQS = 0.17;
    const DataSet data = test::syntheticStates(0.5, truth, design);
    RheologyFitSettings settings;
    const RheologyFit paperForm = fitRheology(data, settings);
    settings.pressure.freeBlendExponent = true;
    const RheologyFit extended = fitRheology(data, settings);
    const FrictionFit& f = extended.friction(0.5);
    EXPECT_NEAR(f.constants.blendExponent / 2.5, 1.0, 0.01);
    EXPECT_TRUE(std::isfinite(f.errors.blendExponent));
    EXPECT_NEAR(f.constants.alphaQS / truth.alphaQS, 1.0, 0.01);
    EXPECT_NEAR(f.constants.alphaInt / truth.alphaInt, 1.0, 0.01);
    EXPECT_NEAR(f.constants.alphaInert / truth.alphaInert, 1.0, 0.01);
    EXPECT_NEAR(f.constants.phiC, truth.phiC, 5e-4);
    // The paper's form keeps n = 1 (not fitted) and cannot pass through these states.
    EXPECT_EQ(paperForm.friction(0.5).constants.blendExponent, 1.0);
    EXPECT_FALSE(std::isfinite(paperForm.friction(0.5).errors.blendExponent));
    EXPECT_GT(paperForm.pressure.fit.residualVariance, 100.0 * extended.pressure.fit.residualVariance);
}

TEST(PowerBlendPressureFit, DataOfThePaperLawGiveTheNeutralExponent)
{
    test::SyntheticDesign design;
    design.noise = 0.0;
    const DataSet data = test::syntheticStates(0.5, tableII(0.5), design);
    RheologyFitSettings settings;
    settings.pressure.freeBlendExponent = true;
    EXPECT_NEAR(fitRheology(data, settings).friction(0.5).constants.blendExponent, 1.0, 1e-3);
}

TEST(PowerBlendPressureFit, PerFrictionBlendExponentsRecoverDifferentValues)
{
    ModelConstants a = tableII(0.1), b = tableII(0.5);
    a.blendExponent = 1.0;
    b.blendExponent = 3.0;
    const DataSet data = noiselessAtTwoFrictions(a, b);
    RheologyFitSettings settings;
    settings.pressure.freeBlendExponent = true;
    const RheologyFit shared = fitRheology(data, settings);
    settings.pressure.blendExponentPerFriction = true;
    const RheologyFit perMu = fitRheology(data, settings);
    EXPECT_NEAR(perMu.friction(0.1).constants.blendExponent, 1.0, 0.02);
    EXPECT_NEAR(perMu.friction(0.5).constants.blendExponent, 3.0, 0.06);
    EXPECT_DOUBLE_EQ(shared.friction(0.1).constants.blendExponent, shared.friction(0.5).constants.blendExponent);
    EXPECT_GT(std::fabs(shared.friction(0.5).constants.blendExponent - 3.0), 0.3);
}

// --pressure-law dense-inertial: denseBlend 1 and alphaDense of
// pHat = pQS + (pInt^2 + pQS alphaDense gammaHat^2)/(pInt + pQS) above phiC.
TEST(DenseInertialPressureFit, RecoversAlphaDenseAndTheOtherConstants)
{
    test::SyntheticDesign design;
    design.noise = 0.0;
    ModelConstants truth = tableII(0.5);
    truth.denseBlend = 1.0;
    truth.alphaDense = 3.0;
    truth.alphaQS = 0.17;
    const DataSet data = test::syntheticStates(0.5, truth, design);
    RheologyFitSettings settings;
    const RheologyFit paperForm = fitRheology(data, settings);
    settings.pressure.denseInertial = true;
    const RheologyFit extended = fitRheology(data, settings);
    const FrictionFit& f = extended.friction(0.5);
    EXPECT_EQ(f.constants.denseBlend, 1.0);
    EXPECT_NEAR(f.constants.alphaDense / 3.0, 1.0, 0.02);
    EXPECT_TRUE(std::isfinite(f.errors.alphaDense));
    EXPECT_NEAR(f.constants.alphaQS / truth.alphaQS, 1.0, 0.01);
    EXPECT_NEAR(f.constants.alphaInt / truth.alphaInt, 1.0, 0.01);
    EXPECT_NEAR(f.constants.alphaInert / truth.alphaInert, 1.0, 0.01);
    // The paper's form keeps denseBlend 0 (not fitted) and cannot pass through these states.
    EXPECT_EQ(paperForm.friction(0.5).constants.denseBlend, 0.0);
    EXPECT_FALSE(std::isfinite(paperForm.friction(0.5).errors.alphaDense));
    EXPECT_GT(paperForm.pressure.fit.residualVariance, 100.0 * extended.pressure.fit.residualVariance);
}

TEST(DenseInertialPressureFit, DoesNotCombineWithThePowerBlend)
{
    test::SyntheticDesign design;
    design.noise = 0.0;
    const DataSet data = test::syntheticStates(0.5, tableII(0.5), design);
    RheologyFitSettings settings;
    settings.pressure.denseInertial = true;
    settings.pressure.freeBlendExponent = true;
    EXPECT_THROW(fitRheology(data, settings), FitDataError);
}

// --per-mu-exponents: the three exponents of the pressure law per friction.
TEST(PerFrictionExponents, RecoverDifferentExponentsPerFrictionThatASharedFitCannot)
{
    ModelConstants a = tableII(0.1), b = tableII(0.5);
    a.exponentInt = 0.65;
    b.exponentInt = 0.47;
    a.exponentQS = 0.75;
    const DataSet data = noiselessAtTwoFrictions(a, b);
    RheologyFitSettings settings;
    settings.pressure.rateCoefficientsPerFriction = true;
    settings.pressure.freeExponents = true;
    const RheologyFit shared = fitRheology(data, settings);
    settings.pressure.exponentsPerFriction = true;
    const RheologyFit perMu = fitRheology(data, settings);
    for (const ModelConstants* truth : {&a, &b})
    {
        const double mu = truth == &a ? 0.1 : 0.5;
        const ModelConstants& c = perMu.friction(mu).constants;
        EXPECT_NEAR(c.exponentInt, truth->exponentInt, 0.01) << "mu = " << mu;
        EXPECT_NEAR(c.exponentQS, truth->exponentQS, 0.01) << "mu = " << mu;
        EXPECT_NEAR(c.exponentInert, truth->exponentInert, 0.02) << "mu = " << mu;
        EXPECT_TRUE(std::isfinite(perMu.friction(mu).errors.exponentInt));
    }
    // Shared: one exponentInt for both, away from at least one truth.
    EXPECT_DOUBLE_EQ(shared.friction(0.1).constants.exponentInt, shared.friction(0.5).constants.exponentInt);
    EXPECT_GT(std::max(std::fabs(shared.friction(0.1).constants.exponentInt - a.exponentInt),
                       std::fabs(shared.friction(0.5).constants.exponentInt - b.exponentInt)),
              0.05);
}

TEST(PerFrictionExponents, NeedFreeExponents)
{
    test::SyntheticDesign design;
    const DataSet data = test::syntheticStates(0.5, tableII(0.5), design);
    RheologyFitSettings settings;
    settings.pressure.exponentsPerFriction = true;
    EXPECT_THROW(fitRheology(data, settings), FitDataError);
}
