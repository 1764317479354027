#include "localRheology.hpp"

#include "dimensionlessGroups.hpp"
#include "invalidParameter.hpp"
#include "stressRatioLaw.hpp"

#include <algorithm>
#include <cmath>

namespace granular
{

void validate(const ContinuumPressure& continuumPressure)
{
    const double r = continuumPressure.normalStressRatio;
    if (!(r > 0.5 && r <= 2.0))
    {
        throw InvalidParameter("normalStressRatio", r, "(0.5, 2] (sigma_gradient / p_mean; 1: p is the mean pressure)");
    }
}

double meanPressure(double pressure, const ContinuumPressure& continuumPressure)
{
    return pressure / continuumPressure.normalStressRatio;  // exact at r = 1
}

LocalState localState(double shearRate, double pressure, const Material& material, const ModelConstants& c,
                      const WellPosedForm* wellPosed, const ContinuumPressure& continuumPressure)
{
    const double pMean = meanPressure(pressure, continuumPressure);
    LocalState s;
    s.inertialNumber = inertialNumber(shearRate, pMean, material);
    s.gammaHat = dimensionlessShearRate(shearRate, material);
    s.pHat = dimensionlessPressure(pMean, material);
    s.eta = stressRatio(s.inertialNumber, s.gammaHat, s.pHat, c, wellPosed);
    s.phi = volumeFraction(s.pHat, s.gammaHat, c);
    s.regime = regime(std::min(s.phi, 1.0), s.gammaHat, c);
    return s;
}

double cappedShearStress(double lawStress, double newtonianStress, CapForm form)
{
    if (form == CapForm::hard) return std::min(lawStress, newtonianStress);
    // a b / (a + b) as small / (1 + small / large): the sum of two huge stresses would overflow.
    const double small = std::min(lawStress, newtonianStress), large = std::max(lawStress, newtonianStress);
    return large > 0.0 ? small / (1.0 + small / large) : 0.0;
}

void validate(const Regularisation& r)
{
    requirePositive("gammaDotMin", r.gammaDotMin);
    requireNonNegative("nuMin", r.nuMin);
    requirePositive("nuMax", r.nuMax);
    if (!(r.nuMax > r.nuMin)) throw InvalidParameter("nuMax", r.nuMax, "(nuMin, inf)");
    requireNonNegative("pMin", r.pressureMin);
}

namespace
{
// The pressure the regularised law sees: the solved one, floored at pMin and 0.
double flooredPressure(double pressure, const Regularisation& r)
{
    return std::max({pressure, r.pressureMin, 0.0});
}
}  // namespace

double kinematicViscosity(double shearRate, double pressure, double bulkDensity, const Material& material,
                          const ModelConstants& c, const Regularisation& r, const WellPosedForm* wellPosed,
                          const ContinuumPressure& continuumPressure)
{
    const double gammaDot = std::max(shearRate, r.gammaDotMin);
    const double p = meanPressure(flooredPressure(pressure, r), continuumPressure);
    const double I = inertialNumber(gammaDot, p, material);
    if (!std::isfinite(I)) return r.nuMin;  // no pressure to carry a stress (p = 0 or below the smallest double / rhoS)
    const double eta = std::max(stressRatio(I, dimensionlessShearRate(gammaDot, material),
                                            dimensionlessPressure(p, material), c, wellPosed),
                                0.0);
    // Compare before dividing so that a huge p over a tiny gammaDot cannot overflow.
    const double stress = eta * p;  // tau = eta p_mean, the stress the continuum carries
    const double newtonianStress = r.nuMax * bulkDensity * gammaDot;
    if (r.capForm == CapForm::harmonic)  // <= nuMax rho gammaDot: the quotient cannot overflow
        return std::max(cappedShearStress(stress, newtonianStress, r.capForm) / (bulkDensity * gammaDot), r.nuMin);
    if (stress >= newtonianStress) return r.nuMax;
    return std::max(stress / (bulkDensity * gammaDot), r.nuMin);
}

double shearRateAtViscosityCap(double pressure, double bulkDensity, const Material& material,
                               const ModelConstants& c, const Regularisation& r, const WellPosedForm* wellPosed,
                               const ContinuumPressure& continuumPressure)
{
    const double floored = flooredPressure(pressure, r);
    if (!(floored > 0.0)) return 0.0;
    const double pMean = meanPressure(floored, continuumPressure);
    double gammaDot = c.etaS * pMean / (bulkDensity * r.nuMax);
    for (int iteration = 0; iteration < 50; ++iteration)
    {
        const double eta = std::max(stressRatio(inertialNumber(gammaDot, pMean, material),
                                                dimensionlessShearRate(gammaDot, material),
                                                dimensionlessPressure(pMean, material), c, wellPosed),
                                    0.0);
        const double next = eta * pMean / (bulkDensity * r.nuMax);
        const bool converged = std::fabs(next - gammaDot) <= 1e-14 * gammaDot;
        gammaDot = next;
        if (converged) break;
    }
    return gammaDot;
}

}  // namespace granular
