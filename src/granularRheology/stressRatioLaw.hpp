#ifndef GRANULAR_STRESS_RATIO_LAW_HPP
#define GRANULAR_STRESS_RATIO_LAW_HPP

#include "modelConstants.hpp"

#include <vector>

namespace granular
{

// The stress-ratio law, Eqs. (eta_hard)-(eta_final) of the paper:
//   eta(I, gammaHat) = etaHard(I) - etaSoft(gammaHat)
//   etaHard(I)       = etaS + alpha1 / ((I0/I)^beta1 + 1)
//   etaSoft(gammaHat) = alpha2 / ((gammaHat0/gammaHat)^beta2 + 1)
// written as alpha x^b/(x^b + x0^b) so that I = 0 and gammaHat = 0 are regular.

double etaHard(double inertialNumber, const ModelConstants& constants);  // I = +inf gives etaS + alpha1
double etaSoft(double gammaHat, const ModelConstants& constants);
double stressRatio(double inertialNumber, double gammaHat, const ModelConstants& constants);

// Logarithmic slopes I detaHard/dI and gammaHat detaSoft/dgammaHat.
double etaHardLogSlope(double inertialNumber, const ModelConstants& constants);
double etaSoftLogSlope(double gammaHat, const ModelConstants& constants);

// At fixed pressure, gammaHat = sqrt(pHat) I, so eta depends on the shear rate
// through I alone. This is d eta / d ln(gammaDot) at fixed pressure; where it is
// negative the law is rate-weakening (ill-posed as a flow rule).
double stressRatioRateSlope(double inertialNumber, double pHat, const ModelConstants& constants);

// Intervals [lower, upper] of I in [minI, maxI] where the law is rate-weakening
// at pressure pHat (found on a logarithmic grid and refined by bisection to
// relative accuracy 1e-12). With softness (alpha2 > 0) and pHat > 0 there is
// always a branch starting at minI: for small I, etaSoft (linear in gammaHat)
// outgrows etaHard - etaS (~ I^beta1).
struct Interval
{
    double lower;
    double upper;
};
std::vector<Interval> rateWeakeningIntervals(double pHat, const ModelConstants& constants,
                                             double minI = 1e-12, double maxI = 1e3);

// Solution of eta(I, sqrt(pHat) I) = eta on the rate-strengthening branch.
// flowing = false (and I = 0) where eta is below every value the law takes
// there: the material is static. I = +inf where eta reaches or exceeds the
// largest stress ratio the law can carry at that pressure.
struct InertialNumberSolution
{
    bool flowing;
    double inertialNumber;
};
InertialNumberSolution solveInertialNumber(double eta, double pHat, const ModelConstants& constants);

// Well-posedness of the hard-particle law as an incompressible flow rule
// (Barker, Schaeffer, Bohorquez & Gray, J. Fluid Mech. 779, 2015): with
// nu = I etaHard'(I)/etaHard(I), C = 4 nu^2 - 4 nu + etaHard^2 (1 - nu/2)^2;
// the law is ill-posed where C > 0.
double barkerCoefficient(double inertialNumber, const ModelConstants& constants);

// The well-posed interval of I (C < 0) of the hard-particle law, searched in
// [minI, maxI]; lower = upper = 0 if the law is nowhere well posed there.
// If it is well posed on several intervals, the widest (in log I) is returned.
Interval wellPosedRange(const ModelConstants& constants, double minI = 1e-8, double maxI = 1e3);

}  // namespace granular

#endif
