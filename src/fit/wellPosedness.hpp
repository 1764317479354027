#ifndef GRANULAR_FIT_WELL_POSEDNESS_HPP
#define GRANULAR_FIT_WELL_POSEDNESS_HPP

#include "modelConstants.hpp"
#include "stressRatioLaw.hpp"

#include <string>
#include <vector>

namespace granular::fit
{

// What the report says about a set of constants as a flow rule, all from the
// core: the Barker et al. (2015) well-posed range of the hard-particle law
// etaHard(I) (wellPosedRange), the coefficient C(I) on a grid (barkerCoefficient),
// and the rate-weakening intervals of the full law at a stated pressure
// (rateWeakeningIntervals).
struct WellPosedness
{
    Interval wellPosed{0.0, 0.0};        // lower = upper = 0: nowhere well posed in [minI, maxI]
    double minI = 0.0, maxI = 0.0;       // the range searched
    double pHat = 0.0;                   // pressure of the rate-weakening test
    std::vector<Interval> rateWeakening;
    std::vector<double> curveI, curveC;  // C(I) on a logarithmic grid
};

WellPosedness assessWellPosedness(const ModelConstants& constants, double pHat, double minI = 1e-6, double maxI = 1e2,
                                  int curvePoints = 200);

// Markdown paragraph stating the ranges, e.g. "well posed for 0.0190 < I < 0.851".
std::string describeWellPosedness(const WellPosedness& w);

}  // namespace granular::fit

#endif
