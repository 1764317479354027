#ifndef GRANULAR_FIT_STRESS_RATIO_FIT_HPP
#define GRANULAR_FIT_STRESS_RATIO_FIT_HPP

#include "constantsLayout.hpp"

namespace granular::fit
{

// The stress-ratio law in the paper's two steps (section "Dimensionless groups
// and stress ratio model"):
//  1. hard-particle law: etaS per friction coefficient and the shared I0,
//     alpha1, beta1 from the states with gammaHat <= hardRateMax, residuals
//     eta - etaHard(I);
//  2. softness: gammaHat0, alpha2, beta2 from all states with the hard law
//     fixed, residuals eta - stressRatio(I, gammaHat) (i.e. the departure
//     etaSoft = etaHard - eta);
//  3. (default) all of them refined together on all states, from the values
//     of steps 1-2 ("joint"). Step 2's standard errors are conditional on the
//     hard law of step 1 and too small when the low-rate states cover only
//     part of the I range (seen on synthetic data: gammaHat0 and alpha2 off by
//     5-8 of those errors); the joint errors include that correlation.
// I is the row's inertial number (gammaHat/sqrt(pHat) if absent).
struct StressRatioSettings
{
    double hardRateMax = 3.2e-5;   // the paper's low-rate cut (Fig. 4 inset)
    bool joint = true;
    bool fitHardShape = true;      // false: only etaS is fitted in step 1; I0, alpha1, beta1 stay at their
                                   // start values (too few low-rate states for the shape of etaHard(I))
    bool fitSoftness = true;       // false: gammaHat0, alpha2, beta2 stay at their start values
                                   // (data that do not reach gammaHat ~ gammaHat0), steps 2-3 skipped
};

struct StressRatioFit
{
    LeastSquaresResult hard;
    LeastSquaresResult soft;       // only if fitSoftness
    bool joint = false;
    LeastSquaresResult all;        // step 3, only if joint and fitSoftness
    DataSet hardData;              // states of step 1, in residual order
    DataSet data;                  // states of steps 2 and 3
};

// Throws FitDataError if a state lacks eta, no state is below hardRateMax, or
// there are too few states for the parameters.
StressRatioFit fitStressRatio(const DataSet& data, const std::vector<double>& frictions, const StressRatioSettings& settings,
                              std::vector<ModelConstants>& constants, std::vector<ModelConstants>& errors);

}  // namespace granular::fit

#endif
