#ifndef GRANULAR_FIT_TESTS_SYNTHETIC_DATA_HPP
#define GRANULAR_FIT_TESTS_SYNTHETIC_DATA_HPP

// Synthetic results tables drawn from known constants with the core's laws,
// with multiplicative Gaussian noise from a fixed seed.

#include "dataSet.hpp"

#include "modelConstants.hpp"

#include <vector>

namespace granular::fit::test
{

struct SyntheticDesign
{
    std::vector<double> phiOffsets = {-0.06, -0.03, -0.015, -0.007, -0.003, 0.003, 0.007, 0.015, 0.03, 0.05};
    std::vector<double> rates = {1e-6, 3e-6, 1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1, 3e-1};
    double noise = 0.02;             // relative standard deviation
    unsigned seed = 20120611;
    double peakOffset = -0.002;      // sigma_p/p peaks at phiC + peakOffset
    double peakWidth = 0.012;
};

// One state per (phi, rate): pHat = blendedPressure (1 + noise n1),
// eta = stressRatio(I, gammaHat) (1 + noise n2) with I = gammaHat/sqrt(pHat
// noiseless), sigma_p/p = (0.05 + 1.5 exp(-((phi - phiPeak)/width)^2)) (1 + noise n3).
DataSet syntheticStates(double mu, const ModelConstants& truth, const SyntheticDesign& design = {});

}  // namespace granular::fit::test

#endif
