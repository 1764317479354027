#ifndef GRANULAR_FIT_DATA_SET_HPP
#define GRANULAR_FIT_DATA_SET_HPP

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace granular::fit
{

constexpr double missing = std::numeric_limits<double>::quiet_NaN();

// One steady simple-shear state in the paper's dimensionless units (lengths d,
// stiffness k, density rho_s): the inputs that define it, what is needed to
// reproduce it and its time averages with block-average standard errors.
// Quantities that a source did not provide are NaN (`missing`).
struct StateRow
{
    // The state
    double mu = missing;           // interparticle friction coefficient
    double phi = missing;          // solid volume fraction
    double gammaHat = missing;     // gammaDot d / sqrt(k/(rho_s d))
    std::string contact;           // contact law (hooke, hertz; empty: not given)
    double restitution = missing;  // normal restitution coefficient e

    // Reproduction
    double particles = missing;
    double strain = missing;
    double seed = missing;
    double dt = missing;
    double steps = missing;
    double wallTime = missing;     // seconds
    std::string version;

    // Averages and their standard errors
    double pHat = missing;         // p d/k
    double pHatErr = missing;
    double tauHat = missing;       // tau d/k
    double tauHatErr = missing;
    double eta = missing;          // tau/p
    double etaErr = missing;
    double inertialNumber = missing;  // gammaHat / sqrt(pHat) if not given
    double Z = missing;            // coordination number
    double ZErr = missing;
    double sigmaPOverP = missing;  // sigma_p / p
    double overlap = missing;      // mean delta/d

    std::string source;            // "file:line" the row came from
};

struct DataSet
{
    std::vector<StateRow> rows;
    std::string source;            // file name(s) or "synthetic"
};

// I = gammaHat/sqrt(pHat) unless the row carries its own value.
double inertialNumberOf(const StateRow& row);

// The distinct friction coefficients, ascending (values within 1e-9 are one).
std::vector<double> frictions(const DataSet& data);

// Rows with |mu - value| <= 1e-9.
DataSet withFriction(const DataSet& data, double mu);

// Rows for which keep(row) holds.
DataSet filtered(const DataSet& data, const std::function<bool(const StateRow&)>& keep);

// Rows that differ only in their seed (the same mu, phi, gammaHat, contact,
// restitution, particles and strain: several initial packings of one state)
// become one row: the mean of every average over the packings, and as its error
// the standard error of that mean, sqrt(s^2/n + (rms block error)^2/n), s the
// sample standard deviation across the n packings. Rows with one packing are
// unchanged. Order: first appearance. The merged row's seed is missing, its
// steps and wallTime the sums, its source "file:line+line..."; the set's
// source says how many runs became how many states. Two rows of one state with
// the same (finite) seed are an error naming both (FitDataError).
DataSet averagedOverPackings(const DataSet& data);

// Distinct values of a quantity, ascending, merged within a relative tolerance.
std::vector<double> distinctValues(const DataSet& data, double StateRow::*member, double relativeTolerance = 1e-9);

}  // namespace granular::fit

#endif
