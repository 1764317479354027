#ifndef GRANULAR_SWEEP_SWEEP_PLAN_HPP
#define GRANULAR_SWEEP_SWEEP_PLAN_HPP

#include "dataSet.hpp"

#include <string>
#include <vector>

namespace granular::sweep
{

// One state of a sweep: what granularShear is asked to run. Two states with the
// same key are the same run (the results table is keyed by it).
struct SweepState
{
    double mu = 0.5;
    double phi = 0.58;
    double gammaHat = 1e-3;
    std::string contact = "hooke";
    double restitution = 0.7;
    int particles = 2000;
    double strain = 10.0;
    long seed = 1;
};

// "mu=0.5 phi=0.58 gammaHat=0.001 contact=hooke e=0.7 N=2000 strain=10 seed=1"
// with every number as the results table stores it (%.10g).
std::string stateKey(const SweepState& s);

// The key of a finished row of the results table (same fields, same format).
std::string rowKey(const fit::StateRow& row);

// Every combination of the lists, in the order mu, phi, gammaHat (outer to inner).
std::vector<SweepState> gridStates(const SweepState& common, const std::vector<double>& mus,
                                   const std::vector<double>& phis, const std::vector<double>& rates);

// "a:b:n": n points from a to b, linear (phi) or logarithmic (shear rate).
// Throws std::invalid_argument naming `option` for a malformed range.
std::vector<double> linearRange(const std::string& spec, const std::string& option);
std::vector<double> logRange(const std::string& spec, const std::string& option);

// A list of states as CSV with header; columns mu, phi, gammaHat required,
// contact and e optional (else from `common`). Throws std::invalid_argument
// naming the file and line of a bad entry.
std::vector<SweepState> readStateList(const std::string& path, const SweepState& common);

}  // namespace granular::sweep

#endif
