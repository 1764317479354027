#include "pressureLawFit.hpp"

#include "fitDataError.hpp"

#include "pressureLaw.hpp"

#include <cmath>

namespace granular::fit
{

PressureLawFit fitPressureLaw(const DataSet& data, const std::vector<double>& frictions, const PressureLawSettings& settings,
                              std::vector<ModelConstants>& constants, std::vector<ModelConstants>& errors)
{
    for (const StateRow& row : data.rows)
    {
        if (!(row.pHat > 0.0) || !(row.gammaHat > 0.0))
        {
            throw FitDataError(row.source + ": the pressure fit needs pHat > 0 and gammaHat > 0 (fitted in ln pHat)");
        }
    }
    std::vector<FreeConstant> free = {
        {"alphaQS", &ModelConstants::alphaQS, true},
        {"alphaInt", &ModelConstants::alphaInt, false},
        {"alphaInert", &ModelConstants::alphaInert, false},
    };
    if (settings.freePhiC) free.push_back({"phiC", &ModelConstants::phiC, true});
    if (settings.freeExponents)
    {
        free.push_back({"exponentQS", &ModelConstants::exponentQS, false});
        free.push_back({"exponentInt", &ModelConstants::exponentInt, false});
        free.push_back({"exponentInert", &ModelConstants::exponentInert, false});
    }
    const ConstantsLayout layout(free, frictions);
    PressureLawFit result;
    result.data = data;
    result.fit = fitConstants(
        layout, data,
        [](const StateRow& row, const ModelConstants& c) {
            return std::log(row.pHat) - std::log(blendedPressure(row.phi, row.gammaHat, c));
        },
        constants, errors);
    return result;
}

}  // namespace granular::fit
