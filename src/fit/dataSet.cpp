#include "dataSet.hpp"

#include <algorithm>
#include <cmath>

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

}  // namespace granular::fit
