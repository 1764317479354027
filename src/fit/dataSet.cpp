#include "dataSet.hpp"

#include "fitDataError.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <map>
#include <string>

namespace granular::fit
{

double inertialNumberOf(const StateRow& row)
{
    if (std::isfinite(row.inertialNumber)) return row.inertialNumber;
    return row.gammaHat / std::sqrt(row.pHat);
}

std::vector<double> distinctValues(const DataSet& data, double StateRow::*member, double relativeTolerance)
{
    std::vector<double> values;
    for (const StateRow& row : data.rows) values.push_back(row.*member);
    std::sort(values.begin(), values.end());
    std::vector<double> distinct;
    for (double v : values)
    {
        if (distinct.empty() || std::fabs(v - distinct.back()) > relativeTolerance * std::max(1.0, std::fabs(v)))
        {
            distinct.push_back(v);
        }
    }
    return distinct;
}

std::vector<double> frictions(const DataSet& data)
{
    return distinctValues(data, &StateRow::mu);
}

DataSet filtered(const DataSet& data, const std::function<bool(const StateRow&)>& keep)
{
    DataSet subset{{}, data.source};
    std::copy_if(data.rows.begin(), data.rows.end(), std::back_inserter(subset.rows), keep);
    return subset;
}

DataSet withFriction(const DataSet& data, double mu)
{
    return filtered(data, [mu](const StateRow& row) { return std::fabs(row.mu - mu) <= 1e-9; });
}

namespace
{
// A measured average and its error across the packings of one state.
struct PackingMean
{
    double value;
    double error;
};

PackingMean packingMean(const std::vector<const StateRow*>& packings, double StateRow::*value, double StateRow::*error)
{
    const double n = static_cast<double>(packings.size());
    double sum = 0.0, blockSquares = 0.0;
    for (const StateRow* row : packings)
    {
        sum += row->*value;
        if (error) blockSquares += std::pow(row->*error, 2);
    }
    const double mean = sum / n;
    double deviations = 0.0;
    for (const StateRow* row : packings) deviations += std::pow(row->*value - mean, 2);
    const double betweenPackings = deviations / (n - 1.0) / n;  // s^2 / n
    const double withinRuns = blockSquares / n / n;            // (rms block error)^2 / n
    return {mean, error ? std::sqrt(betweenPackings + withinRuns) : missing};
}

// The state a row is a packing of: everything that defines it but the seed.
// Numbers as printed with 12 digits, so that a value read twice is one key.
std::string stateKey(const StateRow& row)
{
    char key[256];
    std::snprintf(key, sizeof key, "%.12g %.12g %.12g %.12g %.12g %.12g ", row.mu, row.phi, row.gammaHat,
                  row.restitution, row.particles, row.strain);
    return key + row.contact;
}
}  // namespace

DataSet averagedOverPackings(const DataSet& data)
{
    std::vector<std::vector<const StateRow*>> states;
    std::map<std::string, std::size_t> index;
    for (const StateRow& row : data.rows)
    {
        const auto [it, added] = index.emplace(stateKey(row), states.size());
        if (added) states.emplace_back();
        for (const StateRow* other : states[it->second])
        {
            // One packing twice would count as two and shrink the spread.
            if (other->seed == row.seed)
            {
                throw FitDataError("--average-packings: " + other->source + " and " + row.source
                                   + " are the same state with the same seed; give each packing once");
            }
        }
        states[it->second].push_back(&row);
    }
    DataSet merged{{}, data.source};
    for (const std::vector<const StateRow*>& packings : states)
    {
        StateRow row = *packings.front();
        if (packings.size() > 1)
        {
            const auto average = [&packings, &row](double StateRow::*value, double StateRow::*error) {
                const PackingMean m = packingMean(packings, value, error);
                row.*value = m.value;
                if (error) row.*error = m.error;
            };
            average(&StateRow::pHat, &StateRow::pHatErr);
            average(&StateRow::tauHat, &StateRow::tauHatErr);
            average(&StateRow::eta, &StateRow::etaErr);
            average(&StateRow::Z, &StateRow::ZErr);
            average(&StateRow::inertialNumber, nullptr);
            average(&StateRow::sigmaPOverP, nullptr);
            average(&StateRow::overlap, nullptr);
            row.seed = missing;
            row.steps = row.wallTime = 0.0;
            for (const StateRow* p : packings)
            {
                row.steps += p->steps;
                row.wallTime += p->wallTime;
            }
            const std::string firstFile = row.source.substr(0, row.source.rfind(':') + 1);
            for (std::size_t i = 1; i < packings.size(); ++i)
            {
                const std::string& s = packings[i]->source;
                const bool sameFile = !firstFile.empty() && s.compare(0, firstFile.size(), firstFile) == 0;
                row.source += "+" + (sameFile ? s.substr(firstFile.size()) : s);
            }
        }
        merged.rows.push_back(row);
    }
    if (merged.rows.size() < data.rows.size())
    {
        merged.source += " (" + std::to_string(data.rows.size()) + " runs, packings averaged: " + std::to_string(merged.rows.size())
                         + " states)";
    }
    return merged;
}

}  // namespace granular::fit
