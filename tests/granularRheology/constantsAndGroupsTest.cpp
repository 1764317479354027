#include "dimensionlessGroups.hpp"
#include "invalidParameter.hpp"
#include "modelConstants.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

using namespace granular;

namespace
{
const Material glassBeads{1e-3, 2500.0, 7e7};

void expectRejected(const std::function<void()>& call, const std::string& name, const std::string& range)
{
    try
    {
        call();
        ADD_FAILURE() << "no exception for " << name;
    }
    catch (const InvalidParameter& e)
    {
        EXPECT_EQ(e.name(), name);
        const std::string what = e.what();
        EXPECT_NE(what.find(name), std::string::npos) << what;
        EXPECT_NE(what.find(range), std::string::npos) << what;
    }
}
}  // namespace

TEST(ModelConstants, TableValuesOfThePaper)
{
    // Table I (phiC) and Table II (etaS, alphaQS) at the tabulated friction coefficients.
    const double mu[] = {0.0, 0.1, 0.3, 0.5, 1.0};
    const double phiC[] = {0.636, 0.613, 0.596, 0.587, 0.581};
    const double etaS[] = {0.105, 0.268, 0.357, 0.382, 0.405};
    const double alphaQS[] = {0.095, 0.083, 0.14, 0.20, 0.25};
    for (int i = 0; i < 5; ++i)
    {
        const ModelConstants c = tableII(mu[i]);
        EXPECT_DOUBLE_EQ(c.phiC, phiC[i]);
        EXPECT_DOUBLE_EQ(c.etaS, etaS[i]);
        EXPECT_DOUBLE_EQ(c.alphaQS, alphaQS[i]);
        EXPECT_NO_THROW(validate(c));
    }
    const ModelConstants c = tableII(0.5);
    EXPECT_EQ(c.alphaInert, 0.021);
    EXPECT_EQ(c.alphaInt, 0.099);
    EXPECT_EQ(c.I0, 0.32);
    EXPECT_EQ(c.alpha1, 0.37);
    EXPECT_EQ(c.beta1, 1.5);
    EXPECT_EQ(c.gammaHat0, 0.1);
    EXPECT_EQ(c.alpha2, 0.2);
    EXPECT_EQ(c.beta2, 1.0);
    EXPECT_DOUBLE_EQ(c.exponentQS, 2.0 / 3.0);
    EXPECT_EQ(c.exponentInt, 0.5);
    EXPECT_EQ(c.exponentInert, 2.0);
}

TEST(ModelConstants, LinearInterpolationBetweenTabulatedFriction)
{
    EXPECT_NEAR(tableII(0.2).phiC, 0.5 * (0.613 + 0.596), 1e-15);
    EXPECT_NEAR(tableII(0.75).etaS, 0.5 * (0.382 + 0.405), 1e-15);
    EXPECT_NEAR(tableII(0.4).alphaQS, 0.5 * (0.14 + 0.20), 1e-15);
}

TEST(ModelConstants, AccessByEntryName)
{
    ModelConstants c = tableII(0.5);
    *constantByName(c, "I0") = 0.4;
    *constantByName(c, "exponentInert") = 1.8;
    EXPECT_EQ(c.I0, 0.4);
    EXPECT_EQ(c.exponentInert, 1.8);
    EXPECT_EQ(constantByName(static_cast<const ModelConstants&>(c), "phiC"), 0.587);
    EXPECT_EQ(constantByName(c, "nonsense"), nullptr);
    EXPECT_THROW(constantByName(static_cast<const ModelConstants&>(c), "nonsense"), InvalidParameter);
    // Every name reaches a distinct member.
    for (int i = 0; i < modelConstantCount; ++i)
    {
        ModelConstants marked = tableII(0.5);
        *constantByName(marked, modelConstantNames[i]) = -7.0;
        int changed = 0;
        for (int j = 0; j < modelConstantCount; ++j)
            changed += constantByName(static_cast<const ModelConstants&>(marked), modelConstantNames[j]) == -7.0;
        EXPECT_EQ(changed, 1) << modelConstantNames[i];
    }
}

TEST(ModelConstants, RejectsFrictionOutsideTheTable)
{
    expectRejected([] { tableII(-0.1); }, "mu", "[0, 1]");
    expectRejected([] { tableII(1.5); }, "mu", "[0, 1]");
    expectRejected([] { tableII(std::nan("")); }, "mu", "[0, 1]");
}

TEST(ModelConstants, ValidateNamesTheBadConstant)
{
    ModelConstants c = tableII(0.5);
    c.I0 = -1.0;
    expectRejected([&] { validate(c); }, "I0", "(0, inf)");
    c = tableII(0.5);
    c.phiC = 0.9;
    expectRejected([&] { validate(c); }, "phiC", "[0, 0.7405]");
}

TEST(DimensionlessGroups, DefinitionsOfThePaper)
{
    // gammaHat = gammaDot d / sqrt(k/(rho_s d)), I = gammaDot d / sqrt(p/rho_s), pHat = p d/k.
    EXPECT_NEAR(dimensionlessShearRate(100.0, glassBeads), 100.0 * 1e-3 / std::sqrt(7e7 / 2.5), 1e-20);
    EXPECT_NEAR(inertialNumber(100.0, 500.0, glassBeads), 100.0 * 1e-3 / std::sqrt(0.2), 1e-15);
    EXPECT_NEAR(dimensionlessPressure(500.0, glassBeads), 500.0 * 1e-3 / 7e7, 1e-22);
    EXPECT_NEAR(shearRateFromDimensionless(dimensionlessShearRate(3.0, glassBeads), glassBeads), 3.0, 1e-14);
    EXPECT_NEAR(pressureFromDimensionless(dimensionlessPressure(3.0, glassBeads), glassBeads), 3.0, 1e-14);
    EXPECT_NEAR(shearRateFromInertialNumber(inertialNumber(42.0, 300.0, glassBeads), 300.0, glassBeads), 42.0, 1e-12);
    // At fixed pressure gammaHat = sqrt(pHat) I.
    EXPECT_NEAR(dimensionlessShearRate(7.0, glassBeads),
                std::sqrt(dimensionlessPressure(300.0, glassBeads)) * inertialNumber(7.0, 300.0, glassBeads), 1e-18);
}

TEST(DimensionlessGroups, RejectsNegativeArgumentsAndMaterial)
{
    expectRejected([] { inertialNumber(1.0, -1.0, glassBeads); }, "pressure", "[0, inf)");
    expectRejected([] { dimensionlessShearRate(-1.0, glassBeads); }, "shear rate", "[0, inf)");
    expectRejected([] { validate(Material{-1e-3, 2500.0, 7e7}); }, "d", "(0, inf)");
    expectRejected([] { validate(Material{1e-3, 0.0, 7e7}); }, "rhoS", "(0, inf)");
    expectRejected([] { validate(Material{1e-3, 2500.0, std::nan("")}); }, "k", "(0, inf)");
    EXPECT_TRUE(std::isinf(inertialNumber(1.0, 0.0, glassBeads)));
    EXPECT_EQ(inertialNumber(0.0, 0.0, glassBeads), 0.0);
}
