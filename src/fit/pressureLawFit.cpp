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
        if (settings.weightByErrors && !(settings.errorFloor > 0.0) && !(row.pHatErr > 0.0))
        {
            throw FitDataError(row.source + ": --weight-by-errors needs a positive pHatErr at every state (or --error-floor > 0)");
        }
    }
    if (settings.exponentsPerFriction && !settings.freeExponents)
        throw FitDataError("exponents per friction need free exponents (--per-mu-exponents with --free-exponents)");
    const bool weighted = settings.weightByErrors;
    const double floor = settings.errorFloor;
    std::vector<FreeConstant> free = {
        {"alphaQS", &ModelConstants::alphaQS, true},
        {"alphaInt", &ModelConstants::alphaInt, settings.rateCoefficientsPerFriction},
        {"alphaInert", &ModelConstants::alphaInert, settings.rateCoefficientsPerFriction},
    };
    if (settings.freePhiC) free.push_back({"phiC", &ModelConstants::phiC, true});
    if (settings.freeExponents)
    {
        const bool perFriction = settings.exponentsPerFriction;
        free.push_back({"exponentQS", &ModelConstants::exponentQS, perFriction});
        free.push_back({"exponentInt", &ModelConstants::exponentInt, perFriction});
        free.push_back({"exponentInert", &ModelConstants::exponentInert, perFriction});
    }
    if (settings.denseInertial)
    {
        if (settings.freeBlendExponent) throw FitDataError("the power blend and the dense inertial blend do not combine");
        free.push_back({"alphaDense", &ModelConstants::alphaDense, false});
        for (ModelConstants& c : constants)
        {
            c.denseBlend = 1.0;
            if (!(c.alphaDense > 0.0)) c.alphaDense = 1.0;  // searched in log: a positive start
        }
    }
    if (settings.freeBlendExponent) free.push_back({"blendExponent", &ModelConstants::blendExponent, settings.blendExponentPerFriction});
    const ConstantsLayout layout(free, frictions);
    PressureLawFit result;
    result.data = data;
    result.fit = fitConstants(
        layout, data,
        [weighted, floor](const StateRow& row, const ModelConstants& c) {
            const double r = std::log(row.pHat) - std::log(blendedPressure(row.phi, row.gammaHat, c));
            if (!weighted) return r;
            const double relative = row.pHatErr > 0.0 ? row.pHatErr / row.pHat : 0.0;
            return r / std::sqrt(relative * relative + floor * floor);
        },
        constants, errors);
    return result;
}

}  // namespace granular::fit
