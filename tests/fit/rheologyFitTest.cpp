#include "fitDataError.hpp"
#include "rheologyFit.hpp"
#include "syntheticData.hpp"

#include "modelConstants.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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
// Each named constant of the fit within three of its standard errors of the truth.
void expectRecovered(const FrictionFit& f, const ModelConstants& truth, std::initializer_list<const char*> names)
{
    for (const char* name : names)
    {
        expectWithinThreeErrors(name, constantByName(f.constants, name), constantByName(f.errors, name),
                                constantByName(truth, name));
    }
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

TEST(RheologyFit, PhiCFromSlopeCrossingWithinTwoThousandths)
{
    for (double mu : {0.1, 0.5})
    {
        const FrictionFit& f = paperFit().friction(mu);
        ASSERT_TRUE(f.hasCrossing) << f.crossingProblem;
        EXPECT_EQ(f.phiCMethod, "slope crossing") << "the default phiC";
        EXPECT_NEAR(f.crossing.phiC, tableII(mu).phiC, 0.002) << "mu = " << mu;
        expectWithinThreeErrors("phiC", f.crossing.phiC, f.crossing.standardError, tableII(mu).phiC);
        EXPECT_LT(f.crossing.phiBelow, tableII(mu).phiC);
        EXPECT_GT(f.crossing.phiAbove, tableII(mu).phiC);
        EXPECT_GT(f.crossing.slopeBelow, 0.5);
        EXPECT_LT(f.crossing.slopeAbove, 0.5);
    }
}

TEST(RheologyFit, StatesBeyondTheOverlapBoundAreLeftOut)
{
    DataSet data = twoFrictions();
    const std::size_t all = data.rows.size();
    std::size_t marked = 0;
    for (StateRow& row : data.rows)
    {
        row.overlap = row.pHat;  // delta/d ~ pd/k, as in the paper
        marked += row.overlap > 0.07;
    }
    ASSERT_GT(marked, 0u) << "the synthetic design reaches the bound";
    const RheologyFit fit = fitRheology(data, RheologyFitSettings{});
    EXPECT_EQ(fit.leftOutByOverlap, marked);
    EXPECT_EQ(fit.data.rows.size(), all - marked);
    for (const StateRow& row : fit.data.rows) EXPECT_LE(row.overlap, 0.07);

    RheologyFitSettings tight;
    tight.maxOverlap = 1e-12;
    try
    {
        fitRheology(data, tight);
        FAIL() << "no state is left to fit";
    }
    catch (const FitDataError& e)
    {
        EXPECT_NE(std::string(e.what()).find("--max-overlap"), std::string::npos) << e.what();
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
        expectRecovered(f, truth, {"alphaQS", "alphaInt", "alphaInert"});
        EXPECT_TRUE(std::isnan(f.errors.exponentQS)) << "exponents are fixed by default";
    }
    // 2 % multiplicative noise. The pressure fit holds phiC fixed, and the
    // states 0.003 from phiC move by 2 % for a 1e-4 shift of phiC, so the
    // residual is the noise only with the best-fitting phiC (the blend fit's);
    // the default phiC (slope crossing, 1e-4 off here) may add a little.
    const LeastSquaresResult& p = paperFit().pressure.fit;
    EXPECT_GT(std::sqrt(p.residualVariance), 0.016);
    EXPECT_LT(std::sqrt(p.residualVariance), 1.5 * 0.02);
    RheologyFitSettings blend;
    blend.phiCFromBlendFit = true;
    const RheologyFit withBlendPhiC = fitRheology(twoFrictions(), blend);
    EXPECT_EQ(withBlendPhiC.friction(0.5).phiCMethod, "blend fit");
    EXPECT_NEAR(std::sqrt(withBlendPhiC.pressure.fit.residualVariance), 0.02, 0.004);
}

TEST(RheologyFit, StressRatioLawRecoveredWithinThreeStandardErrors)
{
    ASSERT_TRUE(paperFit().hasStressRatio);
    ASSERT_TRUE(paperFit().stressRatio.joint) << "the joint refinement is the default";
    for (double mu : {0.1, 0.5})
    {
        const FrictionFit& f = paperFit().friction(mu);
        const ModelConstants truth = tableII(mu);
        expectRecovered(f, truth, {"etaS", "I0", "alpha1", "beta1", "gammaHat0", "alpha2", "beta2"});
    }
}

TEST(RheologyFit, FreedExponentsRecoverThePapersChoice)
{
    RheologyFitSettings settings;
    settings.pressure.freeExponents = true;
    settings.pressure.freePhiC = true;
    const RheologyFit fit = fitRheology(twoFrictions(), settings);
    const FrictionFit& f = fit.friction(0.5);
    expectRecovered(f, tableII(0.5), {"exponentQS", "exponentInt", "exponentInert", "phiC"});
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
        expectRecovered(f, tableII(mu), {"etaS", "I0", "alpha1", "beta1"});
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
    expectRecovered(f, tableII(0.5), {"etaS", "beta1"});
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
