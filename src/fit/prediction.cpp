#include "prediction.hpp"

#include "stressRatioLaw.hpp"

#include <algorithm>
#include <cmath>

namespace granular::fit
{

Regime classifyState(const StateRow& state, const ModelConstants& classifying)
{
    return regime(state.phi, state.gammaHat, classifying);
}

StatePrediction predictState(const StateRow& state, const ModelConstants& constants)
{
    StatePrediction s;
    s.state = state;
    s.pModel = blendedPressure(state.phi, state.gammaHat, constants);
    s.pError = s.pModel / state.pHat - 1.0;
    s.phiModel = volumeFraction(state.pHat, state.gammaHat, constants);
    s.phiError = s.phiModel - state.phi;
    if (std::isfinite(state.eta))
    {
        s.etaModel = stressRatio(inertialNumberOf(state), state.gammaHat, constants);
        s.etaError = s.etaModel / state.eta - 1.0;
    }
    return s;
}

namespace
{
double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

ErrorSummary summariseErrors(const std::vector<double>& errors, double tolerance)
{
    std::vector<double> signedErrors, absolute;
    for (double e : errors)
    {
        if (!std::isfinite(e)) continue;
        signedErrors.push_back(e);
        absolute.push_back(std::fabs(e));
    }
    ErrorSummary s;
    s.count = signedErrors.size();
    if (s.count == 0) return s;
    s.median = median(signedErrors);
    s.medianAbs = median(absolute);
    s.maxAbs = *std::max_element(absolute.begin(), absolute.end());
    s.withinTolerance = static_cast<std::size_t>(std::count_if(absolute.begin(), absolute.end(),
                                                               [&](double a) { return a <= tolerance; }));
    return s;
}

std::vector<GroupSummary> summariseByRegime(const std::vector<StatePrediction>& states, const std::vector<Regime>& regimes)
{
    std::vector<GroupSummary> groups;
    const Regime all[] = {Regime::quasiStatic, Regime::intermediate, Regime::inertial};
    for (int g = 0; g <= 3; ++g)
    {
        std::vector<double> p, eta, phi;
        for (std::size_t i = 0; i < states.size(); ++i)
        {
            if (g < 3 && regimes[i] != all[g]) continue;
            p.push_back(states[i].pError);
            eta.push_back(states[i].etaError);
            phi.push_back(states[i].phiError);
        }
        groups.push_back({g < 3 ? regimeName(all[g]) : "all", summariseErrors(p, pTolerance), summariseErrors(eta, etaTolerance),
                          summariseErrors(phi, phiTolerance)});
    }
    return groups;
}

}  // namespace granular::fit
