#ifndef GRANULAR_FIT_CONSTANTS_LAYOUT_HPP
#define GRANULAR_FIT_CONSTANTS_LAYOUT_HPP

#include "dataSet.hpp"
#include "levenbergMarquardt.hpp"

#include "modelConstants.hpp"

#include <functional>
#include <string>
#include <vector>

namespace granular::fit
{

// Which members of ModelConstants a fit frees, and how they map to the
// parameter vector of the least-squares problem. A constant is either shared by
// all friction coefficients or fitted once per friction coefficient (named
// "alphaQS[mu=0.5]"). Every model evaluation of the fits uses the constants
// this layout writes, passed to the core functions.
struct FreeConstant
{
    std::string name;                 // the ModelConstants entry name
    double ModelConstants::*member;
    bool perFriction;
};

// ModelConstants with every entry NaN: the container of standard errors (NaN = not fitted).
ModelConstants notFitted();

// "name[mu=value]"
std::string perFrictionName(const std::string& name, double mu);

// Index of mu in frictions (within 1e-9); throws FitDataError if absent.
int frictionIndex(const std::vector<double>& frictions, double mu);

class ConstantsLayout
{
public:
    ConstantsLayout(std::vector<FreeConstant> constants, std::vector<double> frictions);

    const std::vector<double>& frictions() const { return frictions_; }
    const std::vector<std::string>& names() const { return names_; }

    // Initial vector from per-friction constants (shared ones from the first).
    Eigen::VectorXd initial(const std::vector<ModelConstants>& start) const;

    // The fits here keep every free constant positive (searched in log).
    std::vector<bool> positive() const { return std::vector<bool>(names_.size(), true); }

    // Writes x into the per-friction constants.
    void apply(const Eigen::VectorXd& x, std::vector<ModelConstants>& constants) const;

    // Writes the standard errors of a fit into per-friction error containers.
    void applyErrors(const LeastSquaresResult& fit, std::vector<ModelConstants>& errors) const;

private:
    struct Slot
    {
        double ModelConstants::*member;
        int friction;  // -1: all frictions
    };
    std::vector<double> frictions_;
    std::vector<std::string> names_;
    std::vector<Slot> slots_;
};

// A residual of one state for given constants, e.g. ln pHat - ln blendedPressure(...).
using StateResidual = std::function<double(const StateRow&, const ModelConstants&)>;

// Least-squares fit of the layout's free constants to the states (each state
// evaluated with the constants of its friction coefficient). `constants` holds
// the start on entry and the fitted values on return; the standard errors of
// the free constants are written into `errors`.
LeastSquaresResult fitConstants(const ConstantsLayout& layout, const DataSet& data, const StateResidual& residual,
                                std::vector<ModelConstants>& constants, std::vector<ModelConstants>& errors);

}  // namespace granular::fit

#endif
