#include "syntheticData.hpp"

#include "pressureLaw.hpp"
#include "stressRatioLaw.hpp"

#include <cmath>
#include <random>
#include <string>

namespace granular::fit::test
{

DataSet syntheticStates(double mu, const ModelConstants& truth, const SyntheticDesign& design)
{
    std::mt19937 generator(design.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    DataSet data{{}, "synthetic"};
    for (double offset : design.phiOffsets)
    {
        for (double rate : design.rates)
        {
            StateRow row;
            row.mu = mu;
            row.phi = truth.phiC + offset;
            row.gammaHat = rate;
            const double p = blendedPressure(row.phi, rate, truth);
            row.inertialNumber = rate / std::sqrt(p);
            row.pHat = p * (1.0 + design.noise * normal(generator));
            row.eta = stressRatio(row.inertialNumber, rate, truth) * (1.0 + design.noise * normal(generator));
            const double x = (offset - design.peakOffset) / design.peakWidth;
            row.sigmaPOverP = (0.05 + 1.5 * std::exp(-x * x)) * (1.0 + design.noise * normal(generator));
            row.source = "synthetic:" + std::to_string(data.rows.size() + 1);
            data.rows.push_back(row);
        }
    }
    return data;
}

}  // namespace granular::fit::test
