#include "coeffsDictionary.hpp"
#include "constantsLayout.hpp"
#include "fitDataError.hpp"
#include "resultsCsv.hpp"
#include "wellPosedness.hpp"

#include "modelConstants.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace granular;
using namespace granular::fit;

namespace
{
ModelConstants unusualConstants()
{
    ModelConstants c = tableII(0.3);
    c.phiC = 0.59612345;
    c.alphaInert = 0.0234567;
    c.exponentInt = 0.51234;
    c.blendExponent = 1.7654321;
    c.alphaDense = 2.3456789;
    return c;
}

// Jop, Forterre & Pouliquen (2006) mu(I) = mus + (mud - mus)/(I0/I + 1) is
// etaHard with etaS = mus, alpha1 = mud - mus, beta1 = 1.
ModelConstants jopLaw()
{
    ModelConstants c = tableII(0.5);
    c.etaS = 0.382;
    c.alpha1 = 0.643 - 0.382;
    c.I0 = 0.279;
    c.beta1 = 1.0;
    c.alpha2 = 0.0;
    return c;
}
}  // namespace

TEST(CoeffsDictionary, RoundTripGivesTheNumbersBack)
{
    const ModelConstants values = unusualConstants();
    ModelConstants errors = notFitted();
    errors.phiC = 0.0004;
    errors.alphaInert = 0.0012;
    std::ostringstream out;
    writeCoeffsDictionary(out, values, errors, {"granularRheologyCoeffs fitted by granularFit", "source: test"});
    const std::string text = out.str();
    EXPECT_NE(text.find("// source: test"), std::string::npos);
    EXPECT_NE(text.find("phiC           0.59612345; // +- 0.0004"), std::string::npos) << text;
    EXPECT_NE(text.find("beta2          1; // fixed"), std::string::npos) << text;

    std::istringstream in(text);
    const auto entries = parseCoeffsDictionary(in, "granularRheologyCoeffs");
    EXPECT_EQ(entries.size(), static_cast<std::size_t>(modelConstantCount));
    EXPECT_NE(text.find("blendExponent  1.7654321; // fixed"), std::string::npos) << text;
    const ModelConstants back = constantsFromDictionary(entries, "granularRheologyCoeffs");
    for (const char* name : modelConstantNames)
    {
        const double v = constantByName(values, name);
        EXPECT_NEAR(constantByName(back, name), v, 1e-8 * std::fabs(v)) << name;
    }
}

TEST(CoeffsDictionary, ParsesInsideAnOpenFoamStyleCoeffsBlock)
{
    // The fragment as OpenFOAM sees it after #include, with the user's own entries;
    // parseCoeffsDictionary skips directives and comments.
    std::istringstream in("#include \"granularRheologyCoeffs\"\nphiC 0.587; // comment\netaS 0.382;\nalphaQS 0.2;\n");
    const ModelConstants c = constantsFromDictionary(parseCoeffsDictionary(in, "d"), "d");
    EXPECT_EQ(c.phiC, 0.587);
    EXPECT_EQ(c.alphaQS, 0.2);
    EXPECT_EQ(c.blendExponent, 1.0);  // a dictionary written before the entry existed: the paper's blend
    EXPECT_EQ(c.denseBlend, 0.0);     // and the dense inertial blend off
}

TEST(CoeffsDictionary, MissingAndUnknownEntriesAreNamed)
{
    std::istringstream noPhiC("etaS 0.3;\nalphaQS 0.2;\n");
    try
    {
        constantsFromDictionary(parseCoeffsDictionary(noPhiC, "d"), "d");
        FAIL();
    }
    catch (const FitDataError& e)
    {
        EXPECT_NE(std::string(e.what()).find("'phiC' is missing"), std::string::npos) << e.what();
    }
    std::istringstream bad("phiC 0.58;\netaS 0.3;\nalphaQS 0.2;\nalphaQs 0.2;\n");
    EXPECT_THROW(constantsFromDictionary(parseCoeffsDictionary(bad, "d"), "d"), FitDataError);
    std::istringstream noValue("phiC ;\n");
    EXPECT_THROW(parseCoeffsDictionary(noValue, "d"), FitDataError);
}

TEST(ResultsCsv, WrittenRowsReadBack)
{
    StateRow row;
    row.mu = 0.5;
    row.phi = 0.5812345678;
    row.gammaHat = 3.2e-5;
    row.pHat = 1.234e-4;
    row.pHatErr = 2e-6;
    row.eta = 0.41;
    row.contact = "hertz";
    row.version = "0.1.0, dirty";
    row.seed = 17;
    const std::string text = resultsHeader() + formatResultsRow(row);
    std::istringstream in(text);
    const DataSet data = readResults(in, "t.csv");
    ASSERT_EQ(data.rows.size(), 1u);
    const StateRow& back = data.rows[0];
    EXPECT_DOUBLE_EQ(back.phi, 0.5812345678);
    EXPECT_DOUBLE_EQ(back.gammaHat, 3.2e-5);
    EXPECT_DOUBLE_EQ(back.pHatErr, 2e-6);
    EXPECT_EQ(back.contact, "hertz");
    EXPECT_EQ(back.version, "0.1.0; dirty");
    EXPECT_EQ(back.seed, 17);
    EXPECT_TRUE(std::isnan(back.Z)) << "an unmeasured quantity stays missing";
    EXPECT_EQ(back.source, "t.csv:2");
}

TEST(WellPosedness, JopLawIsWellPosedBetweenAbout0019And085)
{
    // Barker et al. (2015), Fig. 2: the Jop et al. law with mus = 0.382,
    // mud = 0.643, I0 = 0.279 is well posed for about 0.019 < I < 0.85.
    const WellPosedness w = assessWellPosedness(jopLaw(), 1e-3);
    EXPECT_NEAR(w.wellPosed.lower, 0.019, 0.002);
    EXPECT_NEAR(w.wellPosed.upper, 0.85, 0.03);
    ASSERT_EQ(w.curveI.size(), w.curveC.size());
    for (std::size_t i = 0; i < w.curveI.size(); ++i)
    {
        const bool inside = w.curveI[i] > w.wellPosed.lower && w.curveI[i] < w.wellPosed.upper;
        EXPECT_EQ(w.curveC[i] < 0.0, inside) << "I = " << w.curveI[i];
    }
    // Hard law (alpha2 = 0): never rate-weakening.
    EXPECT_TRUE(w.rateWeakening.empty());
    const std::string text = describeWellPosedness(w);
    EXPECT_NE(text.find("well posed for 0.019"), std::string::npos) << text;
    EXPECT_NE(text.find("Rate weakening"), std::string::npos) << text;
}

TEST(WellPosedness, SoftLawReportsItsRateWeakeningBranch)
{
    const WellPosedness w = assessWellPosedness(tableII(0.5), 1e-3);
    ASSERT_FALSE(w.rateWeakening.empty());
    EXPECT_EQ(w.rateWeakening.front().lower, w.minI) << "the softness branch starts at the lowest I";
    EXPECT_NE(describeWellPosedness(w).find("at pHat = 0.001"), std::string::npos);
}
