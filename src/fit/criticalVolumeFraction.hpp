#ifndef GRANULAR_FIT_CRITICAL_VOLUME_FRACTION_HPP
#define GRANULAR_FIT_CRITICAL_VOLUME_FRACTION_HPP

#include "dataSet.hpp"
#include "levenbergMarquardt.hpp"

#include "modelConstants.hpp"

#include <limits>
#include <string>

namespace granular::fit
{

// Two independent estimates of the critical volume fraction phiC for one
// friction coefficient (the paper's section "Critical volume fraction").

// (1) Separatrix of the low-rate isochores. Each isochore (fixed phi, at least
// two shear rates) is put on the quasi-static side if its pressure grows more
// slowly than gammaHat^(1/2) between its two lowest rates, on the inertial side
// if faster (the blended law gives exactly 1/2 at phiC). phiC is then
// interpolated between the two sides by fitting the blended pressure law
// (core blendedPressure) with phiC, alphaQS, alphaInert and alphaInt free to
// ln pHat of the states with gammaHat <= lowRateMax; the exponents are taken
// from `fixed`. The cost is then profiled over phiC (step 5e-5 across the
// bracket +- 0.01, the three coefficients refitted at each): the global minimum
// is taken, and the standard error is the larger of the Jacobian's and half the
// range where the cost is within s^2 of its minimum (profile likelihood), since
// pQS ~ (phi - phiC)^(2/3) puts a cusp into the cost at every measured phi;
// if the minimum is on such a cusp (within 2.5e-4 of a measured phi) the error is
// at least half the distance to the nearer neighbouring isochore.
// Throws FitDataError for a single volume fraction or no isochore on one side.
struct SeparatrixEstimate
{
    double mu = 0.0;
    double phiC = 0.0;
    double standardError = 0.0;
    double highestInertialPhi = 0.0;     // the bracket given by the isochores' slopes
    double lowestQuasiStaticPhi = 0.0;
    bool insideBracket = false;          // the fitted phiC lies in the bracket
    double profileLower = 0.0;           // cost within s^2 of its minimum
    double profileUpper = 0.0;
    bool atMeasuredPhi = false;          // within 2.5e-4 of a measured phi (a cusp of the cost)
    LeastSquaresResult fit;              // phiC, alphaQS, alphaInert, alphaInt
};

SeparatrixEstimate separatrixPhiC(const DataSet& oneFriction, const ModelConstants& fixed,
                                  double lowRateMax = std::numeric_limits<double>::infinity());

// (1b) Slope crossing, the separatrix read off the isochores directly (what
// the paper's Fig. 1 shows): the local exponent m = d ln pHat / d ln gammaHat
// of each isochore between its two lowest rates is above fixed.exponentInt (1/2)
// below phiC and below it above phiC, and the blended law gives exactly 1/2
// at phiC for any pair of rates. The two neighbouring isochores that straddle
// 1/2 bracket phiC; inside the bracket phiC is located by the blend fit (1)
// restricted to the two lowest rates of the two isochores on each side
// (m(phi) is too far from linear to interpolate), or, if that fit fails or
// leaves the bracket, by linear interpolation of m with the bracket's
// uniform spread (width/sqrt 12) as error. If noise makes m cross 1/2 more
// than once, the crossing nearest the median of all crossings is taken and
// the error covers all of them. Unlike (1) on all states, the far isochores
// (where the law's form fits worse) do not pull phiC.
// Throws FitDataError without isochores on both sides.
struct SlopeCrossingEstimate
{
    double mu = 0.0;
    double phiC = 0.0;
    double standardError = 0.0;
    double phiBelow = 0.0, slopeBelow = 0.0;   // the straddling isochores
    double phiAbove = 0.0, slopeAbove = 0.0;
    int crossings = 0;                         // sign changes of m - 1/2 along phi
    std::string method;                        // "local blend fit" or "linear interpolation"
};

SlopeCrossingEstimate slopeCrossingPhiC(const DataSet& oneFriction, const ModelConstants& fixed,
                                        double lowRateMax = std::numeric_limits<double>::infinity());

// (2) Peak of the relative pressure fluctuation sigma_p/p at the lowest shear
// rate that has at least four volume fractions: ln(sigma_p/p) is fitted by a
// parabola in phi through the largest value and up to two neighbours on each
// side; the peak is its vertex, with the error propagated from the parabola's
// covariance. Throws FitDataError if sigma_p/p is not measured, if there are
// fewer than four volume fractions, if the maximum is at an end of the phi
// range (no interior peak), or if the vertex falls outside the states used.
struct FluctuationPeakEstimate
{
    double mu = 0.0;
    double phiPeak = 0.0;
    double standardError = 0.0;
    double gammaHat = 0.0;               // the shear rate used
    int points = 0;
};

FluctuationPeakEstimate fluctuationPeakPhiC(const DataSet& oneFriction);

}  // namespace granular::fit

#endif
