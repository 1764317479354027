#include "modelConstants.hpp"

#include "invalidParameter.hpp"

#include <cstring>
#include <limits>

namespace granular
{

const double tableIIFriction[tableIISize] = {0.0, 0.1, 0.3, 0.5, 1.0};
const double tableIPhiC[tableIISize] = {0.636, 0.613, 0.596, 0.587, 0.581};
const double tableIIEtaS[tableIISize] = {0.105, 0.268, 0.357, 0.382, 0.405};
const double tableIIAlphaQS[tableIISize] = {0.095, 0.083, 0.14, 0.20, 0.25};

ModelConstants tableII(double mu)
{
    if (!(mu >= tableIIFriction[0] && mu <= tableIIFriction[tableIISize - 1]))
    {
        throw InvalidParameter("mu", mu, "[0, 1] (the range of the paper's Table II; outside it give phiC, etaS and alphaQS explicitly)");
    }
    int upper = 1;
    while (upper < tableIISize - 1 && mu > tableIIFriction[upper]) ++upper;
    const int lower = upper - 1;
    const double w = (mu - tableIIFriction[lower]) / (tableIIFriction[upper] - tableIIFriction[lower]);
    auto interpolate = [&](const double* values) { return (1.0 - w) * values[lower] + w * values[upper]; };

    ModelConstants constants;
    constants.phiC = interpolate(tableIPhiC);
    constants.etaS = interpolate(tableIIEtaS);
    constants.alphaQS = interpolate(tableIIAlphaQS);
    return constants;
}

const char* const modelConstantNames[modelConstantCount] = {
    "phiC", "etaS", "alphaQS", "alphaInert", "alphaInt", "I0", "alpha1",
    "beta1", "gammaHat0", "alpha2", "beta2", "exponentQS", "exponentInt", "exponentInert", "blendExponent",
    "denseBlend", "alphaDense"};

double* constantByName(ModelConstants& c, const char* name)
{
    double* const members[modelConstantCount] = {
        &c.phiC, &c.etaS, &c.alphaQS, &c.alphaInert, &c.alphaInt, &c.I0, &c.alpha1,
        &c.beta1, &c.gammaHat0, &c.alpha2, &c.beta2, &c.exponentQS, &c.exponentInt, &c.exponentInert, &c.blendExponent,
        &c.denseBlend, &c.alphaDense};
    for (int i = 0; i < modelConstantCount; ++i)
    {
        if (std::strcmp(name, modelConstantNames[i]) == 0) return members[i];
    }
    return nullptr;
}

double constantByName(const ModelConstants& c, const char* name)
{
    const double* member = constantByName(const_cast<ModelConstants&>(c), name);
    if (!member) throw InvalidParameter(name, std::numeric_limits<double>::quiet_NaN(), "one of the model constant names");
    return *member;
}

void validate(const ModelConstants& c)
{
    // A random close packing bound would be tighter, but any phiC below the
    // densest packing is admissible for a fitted law.
    requirePositive("phiC", c.phiC);
    requireInRange("phiC", c.phiC, 0.0, 0.7405);
    requireNonNegative("etaS", c.etaS);
    requirePositive("alphaQS", c.alphaQS);
    requirePositive("alphaInert", c.alphaInert);
    requirePositive("alphaInt", c.alphaInt);
    requirePositive("I0", c.I0);
    requireNonNegative("alpha1", c.alpha1);
    requirePositive("beta1", c.beta1);
    requirePositive("gammaHat0", c.gammaHat0);
    requireNonNegative("alpha2", c.alpha2);
    requirePositive("beta2", c.beta2);
    requirePositive("exponentQS", c.exponentQS);
    requirePositive("exponentInt", c.exponentInt);
    requirePositive("exponentInert", c.exponentInert);
    requirePositive("blendExponent", c.blendExponent);
    requireInRange("denseBlend", c.denseBlend, 0.0, 1.0);
    requireNonNegative("alphaDense", c.alphaDense);
    if (c.denseBlend > 0.0 && c.blendExponent != 1.0)
    {
        throw InvalidParameter("denseBlend", c.denseBlend, "0 when blendExponent != 1 (the two dense forms do not combine)");
    }
}

}  // namespace granular
