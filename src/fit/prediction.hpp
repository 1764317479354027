#ifndef GRANULAR_FIT_PREDICTION_HPP
#define GRANULAR_FIT_PREDICTION_HPP

#include "dataSet.hpp"

#include "modelConstants.hpp"
#include "pressureLaw.hpp"

#include <string>
#include <vector>

namespace granular::fit
{

// A set of constants evaluated on states (usually states it was not fitted
// to). Every model value comes from the core (blendedPressure, stressRatio,
// regimeWeights): the law is not written here.

// The model against one measured state.
//   pModel   = blendedPressure(phi, gammaHat)                  (p at the state's phi and rate)
//   etaModel = stressRatio(I, gammaHat), I = gammaHat/sqrt(pHat) (eta at the measured I)
//   phiModel = volumeFraction(pHat, gammaHat)                  (the solid fraction the model infers
//              from the measured p and rate: what the OpenFOAM model writes as solidFraction)
// Errors are relative: pError = pModel/pHat - 1, etaError = etaModel/eta - 1
// (NaN where the state has no eta); phiError = phiModel - phi is absolute.
// Next to phiC p varies by a factor of several per 0.004 in phi at low rates,
// so a large pError there can be a small phiError.
struct StatePrediction
{
    StateRow state;
    double pModel = missing;
    double pError = missing;
    double phiModel = missing;
    double phiError = missing;
    double etaModel = missing;
    double etaError = missing;
};

// Regime of a state: the largest of the core's regime weights of the
// classifying constants (one classification for every set of constants
// compared side by side, so that the rows of a table are the same states).
Regime classifyState(const StateRow& state, const ModelConstants& classifying);

StatePrediction predictState(const StateRow& state, const ModelConstants& constants);

// Summary of relative errors: median of the signed error, median and maximum
// of |error|, and how many are within `tolerance`. NaNs are skipped.
struct ErrorSummary
{
    std::size_t count = 0;
    double median = missing;
    double medianAbs = missing;
    double maxAbs = missing;
    std::size_t withinTolerance = 0;
};
ErrorSummary summariseErrors(const std::vector<double>& errors, double tolerance);

// One group of states (a regime, or all) for one set of constants.
struct GroupSummary
{
    std::string group;      // "quasi-static", "intermediate", "inertial", "all"
    ErrorSummary p;
    ErrorSummary eta;
    ErrorSummary phi;       // absolute errors of the inferred solid fraction
};

// The predictions of one set of constants on a table, with the regime of each
// state (as classified) and the summaries per regime and over all states.
struct PredictionTable
{
    std::string label;                      // e.g. "fitted", "paper"
    std::vector<StatePrediction> states;
    std::vector<Regime> regimes;            // same order as states
    std::vector<GroupSummary> groups;       // three regimes in core order, then "all"
};

// Tolerances of issue 13's goal: p within 15 %, eta within 3 %.
constexpr double pTolerance = 0.15;
constexpr double etaTolerance = 0.03;
// The inferred solid fraction within 0.003 (absolute; Table I's tolerance on phiC).
constexpr double phiTolerance = 0.003;

// constantsOf(state) gives the constants for a state (e.g. per friction
// coefficient); classifyingOf(state) the constants whose regime weights
// classify it.
template <class ConstantsOf, class ClassifyingOf>
PredictionTable predictTable(const std::string& label, const std::vector<StateRow>& states, ConstantsOf constantsOf,
                             ClassifyingOf classifyingOf);

// Summaries from predictions and their regimes (used by predictTable).
std::vector<GroupSummary> summariseByRegime(const std::vector<StatePrediction>& states, const std::vector<Regime>& regimes);

template <class ConstantsOf, class ClassifyingOf>
PredictionTable predictTable(const std::string& label, const std::vector<StateRow>& states, ConstantsOf constantsOf,
                             ClassifyingOf classifyingOf)
{
    PredictionTable table;
    table.label = label;
    for (const StateRow& state : states)
    {
        table.states.push_back(predictState(state, constantsOf(state)));
        table.regimes.push_back(classifyState(state, classifyingOf(state)));
    }
    table.groups = summariseByRegime(table.states, table.regimes);
    return table;
}

}  // namespace granular::fit

#endif
