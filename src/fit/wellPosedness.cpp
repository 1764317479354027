#include "wellPosedness.hpp"

#include <cmath>
#include <sstream>

namespace granular::fit
{

WellPosedness assessWellPosedness(const ModelConstants& c, double pHat, double minI, double maxI, int curvePoints)
{
    WellPosedness w;
    w.minI = minI;
    w.maxI = maxI;
    w.pHat = pHat;
    w.wellPosed = wellPosedRange(c, minI, maxI);
    w.rateWeakening = rateWeakeningIntervals(pHat, c, minI, maxI);
    for (int i = 0; i < curvePoints; ++i)
    {
        const double I = minI * std::pow(maxI / minI, static_cast<double>(i) / (curvePoints - 1));
        w.curveI.push_back(I);
        w.curveC.push_back(barkerCoefficient(I, c));
    }
    return w;
}

std::string describeWellPosedness(const WellPosedness& w)
{
    std::ostringstream os;
    os.precision(3);
    os << "Barker et al. (J. Fluid Mech. 779, 2015) criterion for the hard-particle law etaHard(I), with "
          "nu = I etaHard'(I)/etaHard(I) and C = 4 nu^2 - 4 nu + etaHard^2 (1 - nu/2)^2 (ill posed where C > 0), "
          "searched in "
       << w.minI << " <= I <= " << w.maxI << ": ";
    if (w.wellPosed.upper == 0.0) os << "**nowhere well posed** in that range.";
    else os << "**well posed for " << w.wellPosed.lower << " < I < " << w.wellPosed.upper << "**, ill posed outside.";
    os << "\n\nRate weakening of the full law (d eta / d ln gammaDot < 0 at fixed pressure) at pHat = " << w.pHat << ": ";
    if (w.rateWeakening.empty()) os << "none in the searched range.";
    for (std::size_t i = 0; i < w.rateWeakening.size(); ++i)
    {
        os << (i ? ", " : "") << w.rateWeakening[i].lower << " < I < " << w.rateWeakening[i].upper;
    }
    os << "\n";
    return os.str();
}

}  // namespace granular::fit
