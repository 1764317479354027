#include "rheologyFit.hpp"

#include "fitDataError.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace granular::fit
{

namespace
{
void requireCompleteStates(const DataSet& data)
{
    if (data.rows.empty()) throw FitDataError(data.source + ": no states to fit");
    for (const StateRow& row : data.rows)
    {
        const std::pair<const char*, double> required[] = {
            {"mu", row.mu}, {"phi", row.phi}, {"gammaHat", row.gammaHat}, {"pHat", row.pHat}};
        for (const auto& [name, value] : required)
        {
            if (!std::isfinite(value))
            {
                throw FitDataError((row.source.empty() ? data.source : row.source) + ": '" + name
                                   + "' is not finite (NaN row); every state needs mu, phi, gammaHat and pHat");
            }
        }
    }
}

// Paper's value as the starting point where Table II covers mu.
double startingEtaS(double mu)
{
    return mu >= 0.0 && mu <= 1.0 ? tableII(mu).etaS : 0.3;
}
}  // namespace

const FrictionFit& RheologyFit::friction(double mu) const
{
    return byFriction.at(frictionIndex(frictions, mu));
}

RheologyFit fitRheology(const DataSet& all, const RheologyFitSettings& settings)
{
    requireCompleteStates(all);
    const DataSet data = filtered(all, [&](const StateRow& r) { return !(r.overlap > settings.maxOverlap); });
    if (data.rows.empty())
    {
        std::ostringstream os;
        os << all.source << ": every state has a mean overlap above " << settings.maxOverlap
           << " (--max-overlap): nothing to fit";
        throw FitDataError(os.str());
    }
    RheologyFit result;
    result.leftOutByOverlap = all.rows.size() - data.rows.size();
    result.data = data;
    result.settings = settings;
    result.frictions = frictions(data);

    std::vector<ModelConstants> constants, errors;
    for (double mu : result.frictions)
    {
        const DataSet oneFriction = withFriction(data, mu);
        FrictionFit f;
        f.mu = mu;
        f.separatrix = separatrixPhiC(oneFriction, settings.start, settings.lowRateMax);
        try
        {
            f.crossing = slopeCrossingPhiC(oneFriction, settings.start, settings.lowRateMax);
            f.hasCrossing = true;
        }
        catch (const FitDataError& e)
        {
            f.crossingProblem = e.what();
        }
        const bool crossing = f.hasCrossing && !settings.phiCFromBlendFit;
        f.phiC = crossing ? f.crossing.phiC : f.separatrix.phiC;
        f.phiCError = crossing ? f.crossing.standardError : f.separatrix.standardError;
        f.phiCMethod = crossing ? "slope crossing" : "blend fit";
        try
        {
            f.peak = fluctuationPeakPhiC(oneFriction);
            f.hasPeak = true;
        }
        catch (const FitDataError& e)
        {
            f.peakProblem = e.what();
        }
        ModelConstants c = settings.start;
        c.phiC = f.phiC;
        c.alphaQS = f.separatrix.fit.value("alphaQS");
        c.etaS = startingEtaS(mu);
        ModelConstants e = notFitted();
        e.phiC = f.phiCError;
        constants.push_back(c);
        errors.push_back(e);
        result.byFriction.push_back(f);
    }

    result.pressure = fitPressureLaw(data, result.frictions, settings.pressure, constants, errors);

    const bool anyEta = std::any_of(data.rows.begin(), data.rows.end(), [](const StateRow& r) { return std::isfinite(r.eta); });
    if (anyEta)
    {
        result.stressRatio = fitStressRatio(data, result.frictions, settings.stressRatio, constants, errors);
        result.hasStressRatio = true;
    }
    else
    {
        result.stressRatioProblem = "no state has a measured eta: the stress-ratio constants are the paper's (not fitted)";
    }
    for (std::size_t k = 0; k < result.frictions.size(); ++k)
    {
        result.byFriction[k].constants = constants[k];
        result.byFriction[k].errors = errors[k];
    }
    return result;
}

}  // namespace granular::fit
