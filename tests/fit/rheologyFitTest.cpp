#include "rheologyFit.hpp"
#include "syntheticData.hpp"

#include "modelConstants.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace granular;
using namespace granular::fit;

namespace
{
DataSet twoFrictions(const test::SyntheticDesign& design = {})
{
    DataSet data = test::syntheticStates(0.1, tableII(0.1), design);
    test::SyntheticDesign other = design;
    other.seed += 1;
    const DataSet second = test::syntheticStates(0.5, tableII(0.5), other);
    data.rows.insert(data.rows.end(), second.rows.begin(), second.rows.end());
    return data;
}

const RheologyFit& paperFit()
{
    static const RheologyFit fit = fitRheology(twoFrictions(), RheologyFitSettings{});
    return fit;
}

void expectWithinThreeErrors(const char* name, double fitted, double error, double truth)
{
    ASSERT_TRUE(std::isfinite(error) && error > 0.0) << name << " has no standard error";
    EXPECT_LT(std::fabs(fitted - truth), 3.0 * error) << name << " = " << fitted << " +- " << error << ", truth " << truth;
}
}  // namespace

TEST(RheologyFit, PhiCFromSeparatrixWithinTwoThousandths)
{
    for (double mu : {0.1, 0.5})
    {
        const FrictionFit& f = paperFit().friction(mu);
        EXPECT_NEAR(f.separatrix.phiC, tableII(mu).phiC, 0.002) << "mu = " << mu;
        expectWithinThreeErrors("phiC", f.separatrix.phiC, f.separatrix.standardError, tableII(mu).phiC);
        EXPECT_TRUE(f.separatrix.insideBracket);
        EXPECT_LT(f.separatrix.highestInertialPhi, tableII(mu).phiC);
        EXPECT_GT(f.separatrix.lowestQuasiStaticPhi, tableII(mu).phiC);
    }
}

TEST(RheologyFit, PhiCFromFluctuationPeakWithinTwoThousandths)
{
    for (double mu : {0.1, 0.5})
    {
        const FrictionFit& f = paperFit().friction(mu);
        ASSERT_TRUE(f.hasPeak) << f.peakProblem;
        const double truePeak = tableII(mu).phiC + test::SyntheticDesign{}.peakOffset;
        EXPECT_NEAR(f.peak.phiPeak, truePeak, 0.002) << "mu = " << mu;
        EXPECT_GT(f.peak.standardError, 0.0);
        EXPECT_DOUBLE_EQ(f.peak.gammaHat, 1e-6);
    }
}

TEST(RheologyFit, PressureLawRecoveredWithinThreeStandardErrors)
{
    for (double mu : {0.1, 0.5})
    {
        const FrictionFit& f = paperFit().friction(mu);
        const ModelConstants truth = tableII(mu);
        expectWithinThreeErrors("alphaQS", f.constants.alphaQS, f.errors.alphaQS, truth.alphaQS);
        expectWithinThreeErrors("alphaInt", f.constants.alphaInt, f.errors.alphaInt, truth.alphaInt);
        expectWithinThreeErrors("alphaInert", f.constants.alphaInert, f.errors.alphaInert, truth.alphaInert);
        EXPECT_TRUE(std::isnan(f.errors.exponentQS)) << "exponents are fixed by default";
    }
    // 2 % multiplicative noise: the rms residual of ln p is about 0.02.
    const LeastSquaresResult& p = paperFit().pressure.fit;
    EXPECT_NEAR(std::sqrt(p.residualVariance), 0.02, 0.004);
}

TEST(RheologyFit, StressRatioLawRecoveredWithinThreeStandardErrors)
{
    ASSERT_TRUE(paperFit().hasStressRatio);
    ASSERT_TRUE(paperFit().stressRatio.joint) << "the joint refinement is the default";
    for (double mu : {0.1, 0.5})
    {
        const FrictionFit& f = paperFit().friction(mu);
        const ModelConstants truth = tableII(mu);
        expectWithinThreeErrors("etaS", f.constants.etaS, f.errors.etaS, truth.etaS);
        expectWithinThreeErrors("I0", f.constants.I0, f.errors.I0, truth.I0);
        expectWithinThreeErrors("alpha1", f.constants.alpha1, f.errors.alpha1, truth.alpha1);
        expectWithinThreeErrors("beta1", f.constants.beta1, f.errors.beta1, truth.beta1);
        expectWithinThreeErrors("gammaHat0", f.constants.gammaHat0, f.errors.gammaHat0, truth.gammaHat0);
        expectWithinThreeErrors("alpha2", f.constants.alpha2, f.errors.alpha2, truth.alpha2);
        expectWithinThreeErrors("beta2", f.constants.beta2, f.errors.beta2, truth.beta2);
    }
}

TEST(RheologyFit, FreedExponentsRecoverThePapersChoice)
{
    RheologyFitSettings settings;
    settings.pressure.freeExponents = true;
    settings.pressure.freePhiC = true;
    const RheologyFit fit = fitRheology(twoFrictions(), settings);
    const FrictionFit& f = fit.friction(0.5);
    expectWithinThreeErrors("exponentQS", f.constants.exponentQS, f.errors.exponentQS, 2.0 / 3.0);
    expectWithinThreeErrors("exponentInt", f.constants.exponentInt, f.errors.exponentInt, 0.5);
    expectWithinThreeErrors("exponentInert", f.constants.exponentInert, f.errors.exponentInert, 2.0);
    expectWithinThreeErrors("phiC", f.constants.phiC, f.errors.phiC, 0.587);
}

TEST(RheologyFit, TwoStepHardLawAloneRecoversItsConstants)
{
    // Without the joint refinement, step 1 (low-rate states) on its own.
    RheologyFitSettings settings;
    settings.stressRatio.joint = false;
    const RheologyFit fit = fitRheology(twoFrictions(), settings);
    ASSERT_FALSE(fit.stressRatio.joint);
    EXPECT_LT(fit.stressRatio.hardData.rows.size(), fit.stressRatio.data.rows.size());
    for (double mu : {0.1, 0.5})
    {
        const FrictionFit& f = fit.friction(mu);
        expectWithinThreeErrors("etaS", f.constants.etaS, f.errors.etaS, tableII(mu).etaS);
        expectWithinThreeErrors("I0", f.constants.I0, f.errors.I0, 0.32);
        expectWithinThreeErrors("alpha1", f.constants.alpha1, f.errors.alpha1, 0.37);
        expectWithinThreeErrors("beta1", f.constants.beta1, f.errors.beta1, 1.5);
    }
}

TEST(RheologyFit, FixedSoftnessFitsOnlyTheHardLaw)
{
    RheologyFitSettings settings;
    settings.stressRatio.fitSoftness = false;
    settings.stressRatio.hardRateMax = 1.0;  // all states, corrected by the fixed (here true) softness
    const RheologyFit fit = fitRheology(twoFrictions(), settings);
    const FrictionFit& f = fit.friction(0.5);
    EXPECT_TRUE(std::isnan(f.errors.alpha2));
    EXPECT_EQ(f.constants.gammaHat0, 0.1);
    EXPECT_EQ(fit.stressRatio.hardData.rows.size(), fit.data.rows.size());
    expectWithinThreeErrors("etaS", f.constants.etaS, f.errors.etaS, 0.382);
    expectWithinThreeErrors("beta1", f.constants.beta1, f.errors.beta1, 1.5);
}

TEST(RheologyFit, PhiCOnAMeasuredVolumeFractionGetsTheSpacingAsItsError)
{
    // An isochore exactly at phiC: the cost has a cusp there, and the fit may sit on it.
    test::SyntheticDesign design;
    design.phiOffsets = {-0.04, -0.02, -0.01, -0.005, 0.0, 0.005, 0.01, 0.02};
    const FrictionFit f = fitRheology(test::syntheticStates(0.5, tableII(0.5), design), {}).friction(0.5);
    EXPECT_NEAR(f.separatrix.phiC, 0.587, 0.002);
    EXPECT_GE(f.separatrix.standardError, 0.0025);
    EXPECT_LE(f.separatrix.profileLower, f.separatrix.phiC);
    EXPECT_GE(f.separatrix.profileUpper + 5e-5, f.separatrix.phiC) << "within one profile step";
    EXPECT_TRUE(f.separatrix.atMeasuredPhi) << "this design does put the minimum on the cusp";
}

TEST(RheologyFit, FixedHardShapeFitsOnlyEtaS)
{
    RheologyFitSettings settings;
    settings.stressRatio.fitHardShape = false;
    settings.stressRatio.fitSoftness = false;
    const RheologyFit fit = fitRheology(twoFrictions(), settings);
    const FrictionFit& f = fit.friction(0.1);
    EXPECT_TRUE(std::isnan(f.errors.I0));
    EXPECT_EQ(f.constants.beta1, 1.5);
    EXPECT_EQ(fit.stressRatio.hard.names.size(), 2u) << "etaS for each of the two frictions";
    expectWithinThreeErrors("etaS", f.constants.etaS, f.errors.etaS, 0.268);
}
