#include "nonLocalFluidity.hpp"

#include "dimensionlessGroups.hpp"
#include "invalidParameter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace granular
{

namespace
{
constexpr double pi = 3.14159265358979323846;

void requireFluidityInput(double fluidity, double stressRatio)
{
    if (std::isnan(fluidity)) throw InvalidParameter("fluidity", fluidity, "a number (< 0 is taken as 0)");
    if (!(stressRatio >= 0.0) || std::isinf(stressRatio))
        throw InvalidParameter("stressRatio", stressRatio, "[0, inf): |tau| / p_mean");
}

// The law's pressure: p_mean of max(p, 0) (free surfaces and air carry none).
double lawPressure(double pressure, const ContinuumPressure& continuumPressure)
{
    if (std::isnan(pressure)) throw InvalidParameter("pressure", pressure, "a number (< 0 is taken as 0)");
    return meanPressure(std::max(pressure, 0.0), continuumPressure);
}

// etaG(mu g) and its slope d etaG / d ln(gammaDot) at fixed pressure.
struct FluidityLaw
{
    double eta;
    double rateSlope;
};

FluidityLaw fluidityLaw(double g, double mu, double pMean, const Material& material, const ModelConstants& c,
                        const WellPosedForm* wellPosed, const RateWeakening& weakening)
{
    const double muS = nonLocalYieldRatio(c);
    const double gammaDot = mu * g;
    if (!(gammaDot > 0.0)) return {muS + weakening.excess, 0.0};  // at rest: the yield ratio (+ the static excess)
    const double I = inertialNumber(gammaDot, pMean, material);
    FluidityLaw law{muS, 0.0};
    const double gammaHat = dimensionlessShearRate(gammaDot, material);
    const double pHat = dimensionlessPressure(pMean, material);
    const double eta = stressRatio(I, gammaHat, pHat, c, wellPosed);
    if (eta > muS) law = {eta, stressRatioRateSlope(I, gammaHat, pHat, c, wellPosed)};
    if (weakening.excess > 0.0 && !std::isinf(I))  // at I = inf (p = 0) the term has faded
    {
        // Delta exp(-x), x = I / I_w; its slope in ln(gammaDot) = ln I + const is -Delta x exp(-x).
        const double term = rateWeakeningTerm(I, weakening);
        law.eta += term;
        law.rateSlope -= I / weakening.inertialNumber * term;
    }
    return law;
}
}  // namespace

void validate(const NonLocalConstants& nonLocal)
{
    requireInRange("amplitude", nonLocal.amplitude, 0.0, 10.0);
}

double nonLocalYieldRatio(const ModelConstants& constants)
{
    return constants.etaS;
}

void validate(const RateWeakening& weakening)
{
    requireInRange("weakening", weakening.excess, 0.0, 1.0);
    if (weakening.excess > 0.0 && !(weakening.inertialNumber > 0.0 && weakening.inertialNumber <= 1.0))
        throw InvalidParameter("weakeningInertialNumber", weakening.inertialNumber, "(0, 1] with weakening > 0");
}

double rateWeakeningTerm(double inertialNumber, const RateWeakening& weakening)
{
    validate(weakening);
    if (!(inertialNumber >= 0.0)) throw InvalidParameter("inertialNumber", inertialNumber, "[0, inf]");
    if (weakening.excess == 0.0) return 0.0;
    return weakening.excess * std::exp(-inertialNumber / weakening.inertialNumber);
}

double restingYieldRatio(const ModelConstants& constants, const RateWeakening& weakening)
{
    validate(weakening);
    return nonLocalYieldRatio(constants) + weakening.excess;
}

void validate(const FlowDependentAmplitude& dependence, const NonLocalConstants& nonLocal)
{
    validate(nonLocal);
    requireInRange("restingAmplitude", dependence.restingAmplitude, 0.0, 10.0);
    if (!(dependence.inertialNumber > 0.0 && dependence.inertialNumber <= 1.0))
        throw InvalidParameter("amplitudeInertialNumber", dependence.inertialNumber, "(0, 1]");
    if (!(dependence.stress >= 0.0 && std::isfinite(dependence.stress)))
        throw InvalidParameter("amplitudeStress", dependence.stress, "[0, inf) Pa (0: by the inertial number)");
    if (dependence.restingAmplitude > 0.0 && dependence.restingAmplitude < nonLocal.amplitude)
    {
        std::ostringstream range;
        range << "[" << nonLocal.amplitude << ", 10] (at least the amplitude A; 0: off)";
        throw InvalidParameter("restingAmplitude", dependence.restingAmplitude, range.str());
    }
}

double restingAmplitude(const NonLocalConstants& nonLocal, const FlowDependentAmplitude& dependence)
{
    validate(dependence, nonLocal);
    return dependence.restingAmplitude > 0.0 ? dependence.restingAmplitude : nonLocal.amplitude;
}

namespace
{
// D(g) = flowing + excess exp(-rate g) [m^2] at one stress ratio and pressure; rate [s]: by stress
// mu d sqrt(rho_s p_mean) / sigma_A (two roots: finite up to p = DBL_MAX), by I_A I(mu, p_mean) / I_A (the I
// of a unit rate; inf where p_mean / rho_s underflows: D falls to A^2 d^2 at any g > 0). excess = 0 where the
// dependence is off or, by I_A, at p_mean = 0 (I_g infinite for any g > 0: the g -> 0 limit taken after p -> 0).
struct AmplitudeFade
{
    double flowing, excess, rate;
};
AmplitudeFade amplitudeFade(double stressRatio, double pressure, const NonLocalConstants& nonLocal,
                            const FlowDependentAmplitude& dependence, const Material& material,
                            const ContinuumPressure& continuumPressure)
{
    validate(dependence, nonLocal);
    const double flowing = fluidityDiffusivity(nonLocal, material);
    const double pMean = lawPressure(pressure, continuumPressure);
    if (dependence.restingAmplitude == 0.0 || (!(dependence.stress > 0.0) && !(pMean > 0.0)))
        return {flowing, 0.0, 0.0};
    const double excess = fluidityDiffusivity({dependence.restingAmplitude}, material) - flowing;
    if (dependence.stress > 0.0)
        return {flowing, excess,
                stressRatio * material.diameter * std::sqrt(material.solidDensity) * std::sqrt(std::max(pMean, 0.0))
                    / dependence.stress};
    return {flowing, excess, inertialNumber(stressRatio, pMean, material) / dependence.inertialNumber};
}
}  // namespace

FluidityDiffusion fluidityDiffusion(double fluidity, double stressRatio, double pressure,
                                    const NonLocalConstants& nonLocal, const FlowDependentAmplitude& dependence,
                                    const Material& material, const ContinuumPressure& continuumPressure)
{
    requireFluidityInput(fluidity, stressRatio);
    const AmplitudeFade fade = amplitudeFade(stressRatio, pressure, nonLocal, dependence, material, continuumPressure);
    const double g = std::max(fluidity, 0.0);
    const double term = fade.excess * std::exp(-(g > 0.0 && fade.rate > 0.0 ? fade.rate * g : 0.0));
    // Where the rate is infinite, D drops from A_rest^2 d^2 at g = 0 to A^2 d^2 at any g > 0: no finite slope, 0.
    return {fade.flowing + term, term > 0.0 && std::isfinite(fade.rate) ? -fade.rate * term : 0.0};
}

double fluidityDiffusionSecant(double fluidity1, double fluidity2, double stressRatio, double pressure,
                               const NonLocalConstants& nonLocal, const FlowDependentAmplitude& dependence,
                               const Material& material, const ContinuumPressure& continuumPressure)
{
    requireFluidityInput(fluidity1, stressRatio);
    requireFluidityInput(fluidity2, stressRatio);
    const double low = std::max(std::min(fluidity1, fluidity2), 0.0);
    if (std::isinf(low) || low == std::max(fluidity1, fluidity2) || std::max(fluidity1, fluidity2) <= 0.0)
        return fluidityDiffusion(low, stressRatio, pressure, nonLocal, dependence, material, continuumPressure).value;
    const double span = std::max(fluidity1, fluidity2) - low;  // > 0, may be inf
    const AmplitudeFade fade = amplitudeFade(stressRatio, pressure, nonLocal, dependence, material, continuumPressure);
    const double k = fade.rate;
    if (!(fade.excess > 0.0) || std::isinf(k)) return fade.flowing;  // D = A^2 d^2 at every g > 0
    if (k == 0.0) return fade.flowing + fade.excess;
    // the mean of exp(-k g) over [low, low + span]: exp(-k low) (1 - exp(-x)) / x with x = k span, -> exp(-k low)
    // as x -> 0; k g formed only where it cannot overflow (above 1e300 exp(-k g) and 1/(k g) are 0)
    auto product = [k](double g) { return k <= 1.0 || g < 1e300 / k ? k * g : HUGE_VAL; };
    const double x = product(span);
    const double mean = x < 1e-8 ? 1.0 - 0.5 * x : (std::isinf(x) ? 0.0 : -std::expm1(-x) / x);
    return fade.flowing + fade.excess * std::exp(-product(low)) * mean;
}

double localFluidity(double stressRatio, double pressure, const Material& material, const ModelConstants& constants,
                     const WellPosedForm* wellPosed, const ContinuumPressure& continuumPressure)
{
    requireFluidityInput(0.0, stressRatio);
    const double pMean = lawPressure(pressure, continuumPressure);
    if (!(stressRatio > nonLocalYieldRatio(constants)) || !(pMean > 0.0)) return 0.0;
    const InertialNumberSolution solution =
        solveInertialNumber(stressRatio, dimensionlessPressure(pMean, material), constants, wellPosed);
    if (!solution.flowing) return 0.0;
    if (std::isinf(solution.inertialNumber)) return std::numeric_limits<double>::infinity();
    return shearRateFromInertialNumber(solution.inertialNumber, pMean, material) / stressRatio;
}

double cooperativityLength(double stressRatio, const NonLocalConstants& nonLocal, const Material& material,
                           const ModelConstants& constants, double stressRatioFloor)
{
    validate(nonLocal);
    requireFluidityInput(0.0, stressRatio);
    requirePositive("stressRatioFloor", stressRatioFloor);
    const double excess = stressRatio - nonLocalYieldRatio(constants);
    return nonLocal.amplitude * material.diameter / std::sqrt(std::sqrt(excess * excess + stressRatioFloor * stressRatioFloor));
}

double fluidityDiffusivity(const NonLocalConstants& nonLocal, const Material& material)
{
    validate(nonLocal);
    const double length = nonLocal.amplitude * material.diameter;
    return length * length;
}

double fluidityStressRatio(double fluidity, double stressRatio, double pressure, const Material& material,
                           const ModelConstants& constants, const WellPosedForm* wellPosed,
                           const ContinuumPressure& continuumPressure, const RateWeakening& weakening)
{
    requireFluidityInput(fluidity, stressRatio);
    validate(weakening);
    return fluidityLaw(std::max(fluidity, 0.0), stressRatio, lawPressure(pressure, continuumPressure), material,
                       constants, wellPosed, weakening)
        .eta;
}

FluiditySource fluiditySource(double fluidity, double stressRatio, double pressure, const Material& material,
                              const ModelConstants& constants, const WellPosedForm* wellPosed,
                              const ContinuumPressure& continuumPressure, const RateWeakening& weakening)
{
    requireFluidityInput(fluidity, stressRatio);
    validate(weakening);
    const double g = std::max(fluidity, 0.0), mu = stressRatio;
    const FluidityLaw law =
        fluidityLaw(g, mu, lawPressure(pressure, continuumPressure), material, constants, wellPosed, weakening);
    FluiditySource source;
    source.value = g * (mu - law.eta);
    // d/dg [g (mu - etaG(mu g))] = mu - etaG - g detaG/dg, and g detaG/dg is
    // the slope in ln(gammaDot) since gammaDot is proportional to g.
    source.derivative = mu - law.eta - law.rateSlope;
    // Newton: Su = s - s' g = g rateSlope, Sp = s'; if s' > 0 it goes into Su.
    double implicit = std::min(source.derivative, 0.0);
    double explicitPart = source.value - implicit * g;
    if (!(explicitPart >= 0.0))  // a rate-weakening law (rateSlope < 0): Picard, always of the right signs
    {
        implicit = -law.eta;
        explicitPart = mu * g;
    }
    source.explicitPart = explicitPart;
    source.implicitCoefficient = implicit;
    return source;
}

void validateBaseLength(double baseLength)
{
    if (!(baseLength >= 0.0))
        throw InvalidParameter("baseLength", baseLength,
                               "[0, inf] grain diameters (0: g = 0 at the base, inf: zero gradient)");
}

namespace
{
// The linear threshold (3) of g = 0 whose source slope at rest is mu - yield.
double linearThreshold(double stressRatio, double yield, const NonLocalConstants& nonLocal, const Material& material,
                       double baseLength)
{
    validate(nonLocal);
    validateBaseLength(baseLength);
    requireFluidityInput(0.0, stressRatio);
    const double excess = stressRatio - yield;
    if (!(excess > 0.0)) return std::numeric_limits<double>::infinity();
    const double xi = nonLocal.amplitude * material.diameter / std::sqrt(excess);
    // atan2(xi, l_b) = atan(xi / l_b): pi/2 at l_b = 0, 0 at l_b = inf, no division.
    return xi * std::atan2(xi, baseLength * material.diameter);
}
}  // namespace

double stoppingHeight(double stressRatio, const NonLocalConstants& nonLocal, const Material& material,
                      const ModelConstants& constants, double baseLength)
{
    return linearThreshold(stressRatio, nonLocalYieldRatio(constants), nonLocal, material, baseLength);
}

double startingHeight(double stressRatio, const NonLocalConstants& nonLocal, const Material& material,
                      const ModelConstants& constants, const RateWeakening& weakening, double baseLength)
{
    return linearThreshold(stressRatio, restingYieldRatio(constants, weakening), nonLocal, material, baseLength);
}

double stoppingStressRatio(double height, const NonLocalConstants& nonLocal, const Material& material,
                           const ModelConstants& constants, double baseLength)
{
    validate(nonLocal);
    validateBaseLength(baseLength);
    requirePositive("height", height);
    // x tan x = h / l_b, x in (0, pi/2]; written cos x h - l_b x sin x = 0,
    // decreasing on [0, pi/2] from h > 0 to -l_b pi/2 <= 0: bisection.
    double x = 0.5 * pi;
    const double lb = baseLength * material.diameter;
    if (std::isinf(lb))
        x = 0.0;
    else if (lb > 0.0)
    {
        double lo = 0.0, hi = 0.5 * pi;
        for (int i = 0; i < 200 && hi - lo > 1e-16; ++i)
        {
            const double mid = 0.5 * (lo + hi);
            (height * std::cos(mid) - lb * mid * std::sin(mid) > 0.0 ? lo : hi) = mid;
        }
        x = 0.5 * (lo + hi);
    }
    const double k = x * nonLocal.amplitude * material.diameter / height;
    return nonLocalYieldRatio(constants) + k * k;
}

double fluidityViscosity(double fluidity, double pressure, double bulkDensity, const Regularisation& regularisation,
                         const ContinuumPressure& continuumPressure)
{
    requireFluidityInput(fluidity, 0.0);
    requirePositive("bulkDensity", bulkDensity);
    const Regularisation& r = regularisation;
    const double pMean = lawPressure(std::max(pressure, r.pressureMin), continuumPressure);
    if (!(pMean > 0.0)) return r.nuMin;  // no pressure to carry a stress, as the local law's viscosity
    const double resistance = bulkDensity * std::max(fluidity, 0.0);  // rho g: nu = pMean / resistance
    if (r.capForm == CapForm::harmonic)  // pMean nuMax / (pMean + rho g nuMax): no overflow, pMean > 0
        return std::max(r.nuMax * pMean / (pMean + resistance * r.nuMax), r.nuMin);
    if (pMean >= r.nuMax * resistance) return r.nuMax;  // compare before dividing
    return std::max(pMean / resistance, r.nuMin);
}

double viscousStressRatio(double viscosity, double shearRate, double pressure, double bulkDensity,
                          double maxStressRatio, const ContinuumPressure& continuumPressure)
{
    if (!(viscosity >= 0.0) || std::isinf(viscosity)) throw InvalidParameter("viscosity", viscosity, "[0, inf)");
    if (std::isnan(shearRate) || std::isinf(shearRate))
        throw InvalidParameter("shearRate", shearRate, "a finite number (< 0 is taken as 0)");
    requirePositive("bulkDensity", bulkDensity);
    if (!(maxStressRatio > 0.0) || std::isinf(maxStressRatio))
        throw InvalidParameter("maxStressRatio", maxStressRatio, "(0, inf)");
    const double pMean = lawPressure(pressure, continuumPressure);
    if (!(pMean > 0.0)) return 0.0;
    const double stress = bulkDensity * viscosity * std::max(shearRate, 0.0);
    if (stress >= maxStressRatio * pMean) return maxStressRatio;  // compare before dividing
    return stress / pMean;
}

double viscosityFluidity(double viscosity, double pressure, double bulkDensity,
                         const ContinuumPressure& continuumPressure)
{
    requirePositive("bulkDensity", bulkDensity);
    const double pMean = lawPressure(pressure, continuumPressure);
    if (!(pMean > 0.0)) return 0.0;
    if (!(viscosity > 0.0) || std::isinf(viscosity))
        throw InvalidParameter("viscosity", viscosity, "(0, inf) where there is contact pressure");
    return pMean / (bulkDensity * viscosity);
}

}  // namespace granular
