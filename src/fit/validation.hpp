#ifndef GRANULAR_FIT_VALIDATION_HPP
#define GRANULAR_FIT_VALIDATION_HPP

#include "prediction.hpp"
#include "rheologyFit.hpp"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace granular::fit
{

// Prediction as the measure of a fit (issue 13): constants evaluated on states
// they were not fitted to, side by side with the paper's constants (Table II
// at the same mu) on the same states, every state classified by the regime
// weights of the constants under test.

struct ValidationSettings
{
    double maxOverlap = 0.07;   // states above this mean overlap are left out (as in the fit)
};

struct Validation
{
    std::string what;                 // "validation of <dictionary> on <table>" or "k-fold cross-validation ..."
    std::string dataSource;
    std::size_t statesRead = 0;
    std::size_t leftOutByFriction = 0;  // other mu than the constants are for (validation only)
    std::size_t leftOutByOverlap = 0;
    PredictionTable tested;           // the constants under test (per fold for cross-validation)
    PredictionTable paper;            // Table II at each state's mu
    std::vector<std::string> notes;   // e.g. the folds
    bool hasConstants = false;        // validation of one set (not cross-validation)
    ModelConstants constants;         // that set
    ModelConstants paperConstants;    // Table II at its mu
};

// The constants (for friction mu) on the states of `data` with that mu.
// Throws FitDataError (message starting with `option`) if no state is left
// or a state lacks phi, gammaHat or a positive pHat.
Validation validateConstants(const DataSet& data, const ModelConstants& constants, double mu, const std::string& constantsSource,
                             const ValidationSettings& settings, const std::string& option = "--validate");

// k-fold cross-validation of the whole fit: the states (after the overlap
// cut of `fitSettings`) are shuffled with `seed` and dealt into k folds; each
// fold is predicted by fitRheology on the other k - 1 (every mu at once).
// Throws FitDataError naming --cross-validate for k < 2 or k > states, and
// naming the fold whose training set the fit rejects.
Validation crossValidate(const DataSet& data, const RheologyFitSettings& fitSettings, int k, unsigned seed);

void writeValidationMarkdown(std::ostream& out, const Validation& v);
nlohmann::json validationToJson(const Validation& v);

}  // namespace granular::fit

#endif
