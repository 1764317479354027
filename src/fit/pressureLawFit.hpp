#ifndef GRANULAR_FIT_PRESSURE_LAW_FIT_HPP
#define GRANULAR_FIT_PRESSURE_LAW_FIT_HPP

#include "constantsLayout.hpp"

namespace granular::fit
{

// The blended pressure law fitted by nonlinear least squares in ln pHat:
// alphaQS per friction coefficient, alphaInt and alphaInert shared (the paper
// finds them mu-independent); optionally phiC per friction and the three
// exponents (2/3, 1/2, 2) freed to test the paper's choice. Residuals are
// ln pHat - ln blendedPressure(phi, gammaHat, constants).
struct PressureLawSettings
{
    bool freeExponents = false;
    // With freeExponents: one set of exponents per friction coefficient
    // instead of shared (--per-mu-exponents; the DEM's p at phiC grows like
    // gammaHat^0.7 at mu = 0.1 and ^0.47 at mu = 1 over 1e-2 ... 3e-1).
    bool exponentsPerFriction = false;
    bool freePhiC = false;
    // Weighted least squares: each residual divided by the state's relative
    // standard error of pHat (pHatErr/pHat, the error of ln pHat), combined in
    // quadrature with errorFloor (a relative error for what the block errors
    // miss: finite size, protocol). Off: every state weighs the same.
    bool weightByErrors = false;
    // alphaInt and alphaInert per friction coefficient instead of shared (the
    // paper finds them mu-independent; the law's form and the dictionary's
    // entries are unchanged: each mu's dictionary carries its own values).
    bool rateCoefficientsPerFriction = false;
    double errorFloor = 0.0;
    // Extension of the law (not the paper's): also fit blendExponent n of the
    // dense blend pHat = (pQS^n + pInt^n)^(1/n), shared by all frictions,
    // starting from the paper's n = 1 (granularFit --pressure-law power-blend).
    bool freeBlendExponent = false;
    // With freeBlendExponent: one blendExponent per friction coefficient
    // instead of shared (--per-mu-blend-exponent).
    bool blendExponentPerFriction = false;
    // Extension of the law (not the paper's): the dense inertial blend,
    // denseBlend = 1 and alphaDense fitted, shared by all frictions also with
    // rateCoefficientsPerFriction (granularFit --pressure-law dense-inertial):
    // per friction it is not determined where a friction's data want no dense
    // term (mu = 1 in validation/phiC/results-full: alphaDense -> 0). denseBlend
    // stays at 1, the largest value that keeps pHat rising with phi: fits that
    // leave it free push it there.
    bool denseInertial = false;
};

struct PressureLawFit
{
    LeastSquaresResult fit;
    DataSet data;                          // the states, in residual order
};

// `constants` (one per friction in `frictions`) carries the start (phiC from
// the separatrix, the rest initial guesses) and receives the fitted values;
// `errors` receives their standard errors. Throws FitDataError for states with
// pHat <= 0 or gammaHat <= 0, or too few/uninformative states.
PressureLawFit fitPressureLaw(const DataSet& data, const std::vector<double>& frictions, const PressureLawSettings& settings,
                              std::vector<ModelConstants>& constants, std::vector<ModelConstants>& errors);

}  // namespace granular::fit

#endif
