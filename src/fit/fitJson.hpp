#ifndef GRANULAR_FIT_FIT_JSON_HPP
#define GRANULAR_FIT_FIT_JSON_HPP

#include "rheologyFit.hpp"
#include "wellPosedness.hpp"

#include <nlohmann/json.hpp>

namespace granular::fit
{

// The machine-readable fit: settings, per-friction constants with standard
// errors, both phiC estimates, fit statistics, the well-posedness summary of
// the reported friction, every state with its model values and residuals, and
// the model curves the plotting script draws (all evaluated here, by the core):
//   curves.isochores     per friction: pHat(gammaHat) at each measured phi (Fig. 1)
//                        and the collapse p/|dphi|^a vs gammaHat/|dphi|^b above
//                        and below phiC (Fig. 5)
//   curves.etaHard       etaHard(I) (Fig. 4) and etaHard - etaS (Fig. 6b)
//   curves.regimeMap     dominant regime on a (gammaHat, phi) grid (Fig. 2)
//   curves.barker        C(I) of the reported friction
nlohmann::json fitToJson(const RheologyFit& fit, double reportMu, const WellPosedness& wellPosedness);

}  // namespace granular::fit

#endif
