#ifndef GRANULAR_FIT_RHEOLOGY_FIT_HPP
#define GRANULAR_FIT_RHEOLOGY_FIT_HPP

#include "criticalVolumeFraction.hpp"
#include "pressureLawFit.hpp"
#include "stressRatioFit.hpp"

#include <limits>
#include <string>
#include <vector>

namespace granular::fit
{

// The whole fit of a results table, in the paper's order: phiC(mu) by the
// separatrix (and, as an independent check, the sigma_p/p peak), the pressure
// law with phiC fixed (unless freed), then the stress-ratio law.
struct RheologyFitSettings
{
    double lowRateMax = std::numeric_limits<double>::infinity();  // states used for the separatrix
    PressureLawSettings pressure;
    StressRatioSettings stressRatio;
    ModelConstants start = tableII(0.5);  // start of the mu-independent constants; the fixed exponents
    // phiC for the model: the isochore slope crossing (the paper's
    // separatrix) unless this is set or there is no crossing; then the blend fit.
    bool phiCFromBlendFit = false;
    // States whose mean overlap delta/d exceeds this are left out: the paper
    // keeps delta/d ~ pd/k <= 0.07, beyond which its overlapping spheres stop
    // being a model of grains (states without a measured overlap are kept).
    double maxOverlap = 0.07;
};

struct FrictionFit
{
    double mu = 0.0;
    SeparatrixEstimate separatrix;        // blend fit to the low-rate isochores
    bool hasCrossing = false;
    SlopeCrossingEstimate crossing;       // slope crossing of the isochores
    std::string crossingProblem;          // why there is no crossing estimate
    double phiC = 0.0;                    // the one the model uses (crossing or blend fit)
    double phiCError = 0.0;
    std::string phiCMethod;               // "slope crossing" or "blend fit"
    bool hasPeak = false;
    FluctuationPeakEstimate peak;
    std::string peakProblem;              // why there is no peak estimate
    ModelConstants constants;             // the fitted constants for this mu
    ModelConstants errors;                // their standard errors (NaN: not fitted)
};

struct RheologyFit
{
    DataSet data;                         // the states fitted
    std::size_t leftOutByOverlap = 0;     // states above settings.maxOverlap
    RheologyFitSettings settings;
    std::vector<double> frictions;
    std::vector<FrictionFit> byFriction;
    PressureLawFit pressure;
    bool hasStressRatio = false;
    StressRatioFit stressRatio;
    std::string stressRatioProblem;       // why the stress ratio was not fitted

    const FrictionFit& friction(double mu) const;  // throws FitDataError if mu was not fitted
};

// Throws FitDataError for an empty table or a state whose mu, phi, gammaHat or
// pHat is not finite, and for everything the individual fits reject.
RheologyFit fitRheology(const DataSet& data, const RheologyFitSettings& settings);

}  // namespace granular::fit

#endif
