#include "stressRatioFit.hpp"

#include "fitDataError.hpp"

#include "stressRatioLaw.hpp"

#include <cmath>
#include <sstream>

namespace granular::fit
{

namespace
{
const FreeConstant hardConstants[] = {
    {"etaS", &ModelConstants::etaS, true},
    {"I0", &ModelConstants::I0, false},
    {"alpha1", &ModelConstants::alpha1, false},
    {"beta1", &ModelConstants::beta1, false},
};
const FreeConstant softConstants[] = {
    {"gammaHat0", &ModelConstants::gammaHat0, false},
    {"alpha2", &ModelConstants::alpha2, false},
    {"beta2", &ModelConstants::beta2, false},
};

double hardResidual(const StateRow& row, const ModelConstants& c)
{
    return row.eta - etaHard(inertialNumberOf(row), c);
}

double fullResidual(const StateRow& row, const ModelConstants& c)
{
    return row.eta - stressRatio(inertialNumberOf(row), row.gammaHat, c);
}
}  // namespace

StressRatioFit fitStressRatio(const DataSet& data, const std::vector<double>& frictions, const StressRatioSettings& settings,
                              std::vector<ModelConstants>& constants, std::vector<ModelConstants>& errors)
{
    for (const StateRow& row : data.rows)
    {
        if (!std::isfinite(row.eta)) throw FitDataError(row.source + ": column 'eta' is empty; the stress-ratio fit needs eta = tau/p for every state");
        if (!(inertialNumberOf(row) >= 0.0)) throw FitDataError(row.source + ": no inertial number (column 'I', or gammaHat >= 0 and pHat > 0)");
    }
    StressRatioFit result;
    result.data = data;
    result.hardData = filtered(data, [&](const StateRow& r) { return r.gammaHat <= settings.hardRateMax; });
    if (result.hardData.rows.empty())
    {
        std::ostringstream os;
        os << data.source << ": no state with gammaHat <= " << settings.hardRateMax
           << ": the hard-particle law etaHard(I) is fitted to low-rate states (raise the low-rate cut or add slow states)";
        throw FitDataError(os.str());
    }
    const std::vector<FreeConstant> hard(std::begin(hardConstants), settings.fitHardShape ? std::end(hardConstants)
                                                                                       : std::begin(hardConstants) + 1);
    const std::vector<FreeConstant> soft(std::begin(softConstants), std::end(softConstants));
    // Step 1 uses eta - stressRatio with the softness at its start values: with
    // the paper's gammaHat0 = 0.1 that is etaHard to O(gammaHat/gammaHat0) at low rates.
    result.hard = fitConstants(ConstantsLayout(hard, frictions), result.hardData, settings.fitSoftness ? hardResidual : fullResidual,
                               constants, errors);
    if (!settings.fitSoftness) return result;
    result.soft = fitConstants(ConstantsLayout(soft, frictions), data, fullResidual, constants, errors);
    result.joint = settings.joint;
    if (settings.joint)
    {
        std::vector<FreeConstant> all = hard;
        all.insert(all.end(), soft.begin(), soft.end());
        result.all = fitConstants(ConstantsLayout(all, frictions), data, fullResidual, constants, errors);
    }
    return result;
}

}  // namespace granular::fit
