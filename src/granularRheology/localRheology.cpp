#include "localRheology.hpp"

#include "dimensionlessGroups.hpp"
#include "invalidParameter.hpp"
#include "stressRatioLaw.hpp"

#include <algorithm>
#include <cmath>

namespace granular
{

LocalState localState(double shearRate, double pressure, const Material& material, const ModelConstants& c,
                      const WellPosedForm* wellPosed)
{
    LocalState s;
    s.inertialNumber = inertialNumber(shearRate, pressure, material);
    s.gammaHat = dimensionlessShearRate(shearRate, material);
    s.pHat = dimensionlessPressure(pressure, material);
    s.eta = stressRatio(s.inertialNumber, s.gammaHat, s.pHat, c, wellPosed);
    s.phi = volumeFraction(s.pHat, s.gammaHat, c);
    s.regime = regime(std::min(s.phi, 1.0), s.gammaHat, c);
    return s;
}

void validate(const Regularisation& r)
{
    requirePositive("gammaDotMin", r.gammaDotMin);
    requireNonNegative("nuMin", r.nuMin);
    requirePositive("nuMax", r.nuMax);
    if (!(r.nuMax > r.nuMin)) throw InvalidParameter("nuMax", r.nuMax, "(nuMin, inf)");
}

double kinematicViscosity(double shearRate, double pressure, double bulkDensity, const Material& material,
                          const ModelConstants& c, const Regularisation& r, const WellPosedForm* wellPosed)
{
    const double gammaDot = std::max(shearRate, r.gammaDotMin);
    const double p = std::max(pressure, 0.0);
    const double I = inertialNumber(gammaDot, p, material);
    if (!std::isfinite(I)) return r.nuMin;  // no pressure to carry a stress (p = 0 or below the smallest double / rhoS)
    const double eta = std::max(stressRatio(I, dimensionlessShearRate(gammaDot, material),
                                            dimensionlessPressure(p, material), c, wellPosed),
                                0.0);
    // Compare before dividing so that a huge p over a tiny gammaDot cannot overflow.
    const double stress = eta * p;
    if (stress >= r.nuMax * bulkDensity * gammaDot) return r.nuMax;
    return std::max(stress / (bulkDensity * gammaDot), r.nuMin);
}

double shearRateAtViscosityCap(double pressure, double bulkDensity, const Material& material,
                               const ModelConstants& c, const Regularisation& r, const WellPosedForm* wellPosed)
{
    if (!(pressure > 0.0)) return 0.0;
    double gammaDot = c.etaS * pressure / (bulkDensity * r.nuMax);
    for (int iteration = 0; iteration < 50; ++iteration)
    {
        const double eta = std::max(stressRatio(inertialNumber(gammaDot, pressure, material),
                                                dimensionlessShearRate(gammaDot, material),
                                                dimensionlessPressure(pressure, material), c, wellPosed),
                                    0.0);
        const double next = eta * pressure / (bulkDensity * r.nuMax);
        const bool converged = std::fabs(next - gammaDot) <= 1e-14 * gammaDot;
        gammaDot = next;
        if (converged) break;
    }
    return gammaDot;
}

}  // namespace granular
