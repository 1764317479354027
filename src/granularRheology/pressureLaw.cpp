#include "pressureLaw.hpp"

#include "invalidParameter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granular
{

namespace
{
void requireState(double phi, double gammaHat)
{
    requireInRange("phi", phi, 0.0, 1.0);
    requireNonNegative("gammaHat", gammaHat);
}

// Written without 1/|phi - phiC|, so phi = phiC and gammaHat = 0 produce no
// infinity or NaN (OpenFOAM traps floating-point exceptions).
struct DiluteBlend
{
    double deltaPower;  // |phi - phiC|^exponentInert
    double inertialNumerator;  // alphaInert gammaHat^2
};

DiluteBlend diluteBlend(double phi, double gammaHat, const ModelConstants& c)
{
    return {std::pow(c.phiC - phi, c.exponentInert), c.alphaInert * gammaHat * gammaHat};
}

// The dense blend (pQS^n + pInt^n)^(1/n) for n = blendExponent. n = 1 is the
// paper's sum, computed as the sum (bit-identical). Otherwise scaled by the
// larger term, so neither a large n nor small contributions overflow or
// underflow to 0/0: larger (1 + (smaller/larger)^n)^(1/n).
double denseBlend(double quasiStatic, double intermediate, double n)
{
    if (n == 1.0) return quasiStatic + intermediate;
    const double larger = std::max(quasiStatic, intermediate);
    if (larger == 0.0) return 0.0;
    const double ratio = std::pow(std::min(quasiStatic, intermediate) / larger, n);
    return larger * std::pow(1.0 + ratio, 1.0 / n);
}
}  // namespace

const char* regimeName(Regime regime)
{
    switch (regime)
    {
        case Regime::quasiStatic: return "quasi-static";
        case Regime::intermediate: return "intermediate";
        case Regime::inertial: return "inertial";
    }
    return "unknown";
}

PressureContributions pressureContributions(double phi, double gammaHat, const ModelConstants& c)
{
    requireState(phi, gammaHat);
    PressureContributions p{0.0, c.alphaInt * std::pow(gammaHat, c.exponentInt), 0.0, 0.0};
    if (phi >= c.phiC)
    {
        p.quasiStatic = c.alphaQS * std::pow(phi - c.phiC, c.exponentQS);
        p.blended = denseBlend(p.quasiStatic, p.intermediate, c.blendExponent);
        return p;
    }
    const DiluteBlend b = diluteBlend(phi, gammaHat, c);
    p.inertial = b.inertialNumerator / b.deltaPower;
    // (1/pInert + 1/pInt)^-1 multiplied through by pInert pInt |phi - phiC|^2.
    const double denominator = b.inertialNumerator + p.intermediate * b.deltaPower;
    p.blended = denominator > 0.0 ? b.inertialNumerator * p.intermediate / denominator : 0.0;
    return p;
}

double blendedPressure(double phi, double gammaHat, const ModelConstants& c)
{
    return pressureContributions(phi, gammaHat, c).blended;
}

double volumeFraction(double pHat, double gammaHat, const ModelConstants& c)
{
    requireNonNegative("pHat", pHat);
    requireNonNegative("gammaHat", gammaHat);
    const double intermediate = c.alphaInt * std::pow(gammaHat, c.exponentInt);
    if (pHat >= intermediate)
    {
        if (c.blendExponent == 1.0)
        {
            return c.phiC + std::pow((pHat - intermediate) / c.alphaQS, 1.0 / c.exponentQS);
        }
        if (pHat == 0.0) return c.phiC;
        // pQS = (pHat^n - pInt^n)^(1/n), scaled by pHat (pInt/pHat <= 1).
        const double n = c.blendExponent;
        const double quasiStatic = pHat * std::pow(1.0 - std::pow(intermediate / pHat, n), 1.0 / n);
        return c.phiC + std::pow(quasiStatic / c.alphaQS, 1.0 / c.exponentQS);
    }
    if (pHat == 0.0) return 0.0;
    // pInert = pHat pInt / (pInt - pHat), and |phi - phiC| = (alphaInert gammaHat^2 / pInert)^(1/exponentInert).
    const double numerator = c.alphaInert * gammaHat * gammaHat * (intermediate - pHat);
    const double product = pHat * intermediate;
    const double smallest = std::numeric_limits<double>::min();
    if (numerator >= smallest && product >= smallest && numerator / 1e300 <= product)
    {
        const double delta = std::pow(numerator / product, 1.0 / c.exponentInert);
        return delta < c.phiC ? c.phiC - delta : 0.0;
    }
    // Tiny pHat or gammaHat (a decaying pressure in the air above the grains):
    // the product or the numerator underflows, and their quotient would be 0/0
    // or x/0 (a floating-point trap in OpenFOAM). The same in logarithms, all
    // of positive numbers here (pHat > 0, gammaHat > 0, pInt > pHat).
    const double logDelta = (std::log(c.alphaInert) + 2.0 * std::log(gammaHat) + std::log(intermediate - pHat)
                             - std::log(pHat) - std::log(intermediate)) / c.exponentInert;
    return logDelta < std::log(c.phiC) ? c.phiC - std::exp(logDelta) : 0.0;
}

RegimeWeights regimeWeights(double phi, double gammaHat, const ModelConstants& c)
{
    const PressureContributions p = pressureContributions(phi, gammaHat, c);
    if (phi >= c.phiC)
    {
        // At phiC with gammaHat = 0 both vanish: the paper's limit there is intermediate.
        if (p.blended == 0.0) return {0.0, 1.0, 0.0};
        if (c.blendExponent == 1.0)
        {
            const double quasiStatic = p.quasiStatic / p.blended;
            return {quasiStatic, 1.0 - quasiStatic, 0.0};
        }
        // (pQS/pHat)^n and (pInt/pHat)^n: they sum to 1, and the rate exponent
        // d ln pHat / d ln gammaHat of the power blend is exponentInt times the second.
        const double quasiStatic = std::pow(p.quasiStatic / p.blended, c.blendExponent);
        return {quasiStatic, 1.0 - quasiStatic, 0.0};
    }
    // Harmonic weight of the inertial part: pHat/pInert = pInt |dphi|^2 / (alphaInert gammaHat^2 + pInt |dphi|^2),
    // divided through by gammaHat^exponentInt so that gammaHat -> 0 gives the inertial limit 1.
    const DiluteBlend b = diluteBlend(phi, gammaHat, c);
    const double intermediateOverRate = c.alphaInt * b.deltaPower;
    const double inertial = intermediateOverRate
        / (c.alphaInert * std::pow(gammaHat, 2.0 - c.exponentInt) + intermediateOverRate);
    return {0.0, 1.0 - inertial, inertial};
}

Regime regime(double phi, double gammaHat, const ModelConstants& c)
{
    const RegimeWeights w = regimeWeights(phi, gammaHat, c);
    if (w.quasiStatic > w.intermediate) return Regime::quasiStatic;
    if (w.inertial > w.intermediate) return Regime::inertial;
    return Regime::intermediate;
}

double pressureRateExponent(double phi, double gammaHat, const ModelConstants& c)
{
    const RegimeWeights w = regimeWeights(phi, gammaHat, c);
    return w.intermediate * c.exponentInt + w.inertial * 2.0;
}

}  // namespace granular
