#include "validation.hpp"

#include "fitDataError.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <random>
#include <sstream>

namespace granular::fit
{

namespace
{
void requireUsable(const StateRow& row, const std::string& option)
{
    if (!std::isfinite(row.phi) || !std::isfinite(row.gammaHat) || !(row.gammaHat > 0.0) || !std::isfinite(row.pHat)
        || !(row.pHat > 0.0))
    {
        throw FitDataError(option + ": state " + row.source + " needs a finite phi, a positive gammaHat and a positive pHat");
    }
}

bool aboveOverlap(const StateRow& row, double maxOverlap)
{
    return std::isfinite(row.overlap) && row.overlap > maxOverlap;
}

// The paper's constants at mu (Table II; tableII throws InvalidParameter for
// mu outside the tabulated [0, 1]).
ModelConstants paperAt(double mu)
{
    return tableII(mu);
}
}  // namespace

Validation validateConstants(const DataSet& data, const ModelConstants& constants, double mu, const std::string& constantsSource,
                             const ValidationSettings& settings, const std::string& option)
{
    validate(constants);
    Validation v;
    v.what = "validation of " + constantsSource + " on " + data.source;
    v.dataSource = data.source;
    v.statesRead = data.rows.size();
    std::vector<StateRow> states;
    for (const StateRow& row : data.rows)
    {
        if (!(std::fabs(row.mu - mu) <= 1e-9)) { ++v.leftOutByFriction; continue; }
        requireUsable(row, option);
        if (aboveOverlap(row, settings.maxOverlap)) { ++v.leftOutByOverlap; continue; }
        states.push_back(row);
    }
    if (states.empty())
    {
        std::ostringstream os;
        os << option << ": " << data.source << " has no state with mu = " << mu << " and mean overlap <= " << settings.maxOverlap
           << " (" << v.leftOutByFriction << " of other mu, " << v.leftOutByOverlap << " above the overlap bound)";
        throw FitDataError(os.str());
    }
    const ModelConstants paper = paperAt(mu);
    v.hasConstants = true;
    v.constants = constants;
    v.paperConstants = paper;
    auto tested = [&](const StateRow&) { return constants; };
    auto ofPaper = [&](const StateRow&) { return paper; };
    v.tested = predictTable("tested", states, tested, tested);
    v.paper = predictTable("paper (Table II)", states, ofPaper, tested);
    return v;
}

Validation crossValidate(const DataSet& data, const RheologyFitSettings& fitSettings, int k, unsigned seed)
{
    std::vector<StateRow> states;
    std::size_t aboveBound = 0;
    for (const StateRow& row : data.rows)
    {
        requireUsable(row, "--cross-validate");
        if (aboveOverlap(row, fitSettings.maxOverlap)) ++aboveBound;
        else states.push_back(row);
    }
    if (k < 2 || static_cast<std::size_t>(k) > states.size())
    {
        throw FitDataError("--cross-validate: K = " + std::to_string(k) + " must be between 2 and the number of states ("
                           + std::to_string(states.size()) + ")");
    }
    // Fisher-Yates with the raw output of mt19937 (its sequence is fixed by
    // the standard; std::shuffle's use of it is not), then fold = position mod k.
    std::vector<std::size_t> order(states.size());
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 generator(seed);
    for (std::size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[generator() % (i + 1)]);
    std::vector<int> fold(states.size());
    for (std::size_t position = 0; position < order.size(); ++position) fold[order[position]] = static_cast<int>(position % k);

    Validation v;
    std::ostringstream what;
    what << k << "-fold cross-validation of granularFit on " << data.source << " (shuffle seed " << seed << ")";
    v.what = what.str();
    v.dataSource = data.source;
    v.statesRead = data.rows.size();
    v.leftOutByOverlap = aboveBound;
    v.tested.label = "fit of the other folds";
    v.paper.label = "paper (Table II)";
    for (int f = 0; f < k; ++f)
    {
        DataSet training{{}, data.source + " without fold " + std::to_string(f + 1)};
        std::vector<StateRow> heldOut;
        for (std::size_t i = 0; i < states.size(); ++i) (fold[i] == f ? heldOut : training.rows).push_back(states[i]);
        RheologyFit fit;
        try
        {
            fit = fitRheology(training, fitSettings);
        }
        catch (const std::exception& e)
        {
            throw FitDataError("--cross-validate: the fit without fold " + std::to_string(f + 1) + " of " + std::to_string(k)
                               + " failed: " + e.what());
        }
        std::map<double, ModelConstants> byMu;
        for (const FrictionFit& ff : fit.byFriction) byMu[ff.mu] = ff.constants;
        auto fitted = [&](const StateRow& s) -> ModelConstants {
            for (const auto& [mu, c] : byMu)
            {
                if (std::fabs(mu - s.mu) <= 1e-9) return c;
            }
            throw FitDataError("--cross-validate: fold " + std::to_string(f + 1) + " holds mu = " + std::to_string(s.mu)
                               + ", which the other folds do not (source " + s.source + ")");
        };
        auto paper = [](const StateRow& s) { return paperAt(s.mu); };
        const PredictionTable t = predictTable("", heldOut, fitted, fitted);
        const PredictionTable p = predictTable("", heldOut, paper, fitted);
        v.tested.states.insert(v.tested.states.end(), t.states.begin(), t.states.end());
        v.tested.regimes.insert(v.tested.regimes.end(), t.regimes.begin(), t.regimes.end());
        v.paper.states.insert(v.paper.states.end(), p.states.begin(), p.states.end());
        v.paper.regimes.insert(v.paper.regimes.end(), p.regimes.begin(), p.regimes.end());
        std::ostringstream note;
        note << "fold " << (f + 1) << ": " << heldOut.size() << " states held out, fitted on " << training.rows.size();
        for (const FrictionFit& ff : fit.byFriction) note << "; mu " << ff.mu << ": phiC " << ff.phiC;
        note << "; alphaInt " << fit.byFriction.front().constants.alphaInt << ", alphaInert "
             << fit.byFriction.front().constants.alphaInert;
        v.notes.push_back(note.str());
    }
    v.tested.groups = summariseByRegime(v.tested.states, v.tested.regimes);
    v.paper.groups = summariseByRegime(v.paper.states, v.paper.regimes);
    return v;
}

namespace
{
std::string percent(double x)
{
    if (!std::isfinite(x)) return "–";
    char b[32];
    std::snprintf(b, sizeof b, "%+.1f %%", 100.0 * x);
    return b;
}

std::string percentAbs(double x)
{
    if (!std::isfinite(x)) return "–";
    char b[32];
    std::snprintf(b, sizeof b, "%.1f %%", 100.0 * x);
    return b;
}

std::string absolute(double x, bool withSign)
{
    if (!std::isfinite(x)) return "–";
    char b[32];
    std::snprintf(b, sizeof b, withSign ? "%+.4f" : "%.4f", x);
    return b;
}

enum class Quantity { pressure, stressRatio, solidFraction };

void summaryTable(std::ostream& out, const Validation& v, Quantity q)
{
    const bool relative = q != Quantity::solidFraction;
    const double tolerance = q == Quantity::pressure ? pTolerance : q == Quantity::stressRatio ? etaTolerance : phiTolerance;
    auto shown = [&](double x, bool withSign) { return relative ? (withSign ? percent(x) : percentAbs(x)) : absolute(x, withSign); };
    out << "| regime | states | constants | median error | median abs. error | max abs. error | within " << shown(tolerance, false)
        << " |\n|---|---:|---|---:|---:|---:|---:|\n";
    for (std::size_t g = 0; g < v.tested.groups.size(); ++g)
    {
        for (const PredictionTable* t : {&v.tested, &v.paper})
        {
            const GroupSummary& group = t->groups[g];
            const ErrorSummary& s = q == Quantity::pressure ? group.p : q == Quantity::stressRatio ? group.eta : group.phi;
            out << "| " << group.group << " | " << s.count << " | " << t->label << " | " << shown(s.median, true) << " | "
                << shown(s.medianAbs, false) << " | " << shown(s.maxAbs, false) << " | " << s.withinTolerance << "/" << s.count
                << " |\n";
        }
    }
    out << "\n";
}
}  // namespace

void writeValidationMarkdown(std::ostream& out, const Validation& v)
{
    out << "# Prediction errors\n\n" << v.what << ".\n\n";
    out << v.statesRead << " states read; " << v.tested.states.size() << " predicted";
    if (v.leftOutByFriction) out << "; " << v.leftOutByFriction << " of another friction coefficient left out";
    if (v.leftOutByOverlap) out << "; " << v.leftOutByOverlap << " above the mean-overlap bound left out";
    out << ".\n\nErrors are model/DEM - 1: p from blendedPressure(phi, gammaHat), eta from stressRatio(I, gammaHat) at the "
           "measured I = gammaHat/sqrt(pHat). Regimes: the largest regime weight (core's regimeWeights) of the constants "
           "under test, the same states in both rows.\n\n";
    out << "## Pressure pHat\n\n";
    summaryTable(out, v, Quantity::pressure);
    out << "## Stress ratio eta\n\n";
    summaryTable(out, v, Quantity::stressRatio);
    out << "## Inferred solid fraction\n\nphi_model = volumeFraction(pHat, gammaHat) (the core's inverse, what the OpenFOAM model "
           "writes as solidFraction) from the DEM's p and rate; absolute error phi_model - phi.\n\n";
    summaryTable(out, v, Quantity::solidFraction);
    if (!v.notes.empty())
    {
        out << "## Folds\n\n";
        for (const std::string& n : v.notes) out << "- " << n << "\n";
        out << "\n";
    }
    out << "## States\n\n| mu | phi | gammaHat | regime | pHat (DEM) | p error | p error (paper) | eta (DEM) | eta error | eta error "
           "(paper) | phi error | phi error (paper) |\n|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (std::size_t i = 0; i < v.tested.states.size(); ++i)
    {
        const StatePrediction& t = v.tested.states[i];
        const StatePrediction& p = v.paper.states[i];
        char b[400];
        std::snprintf(b, sizeof b, "| %g | %.4f | %.3g | %s | %.4g | %s | %s | %.4g | %s | %s | %s | %s |\n", t.state.mu,
                      t.state.phi, t.state.gammaHat, regimeName(v.tested.regimes[i]), t.state.pHat, percent(t.pError).c_str(),
                      percent(p.pError).c_str(), t.state.eta, percent(t.etaError).c_str(), percent(p.etaError).c_str(),
                      absolute(t.phiError, true).c_str(), absolute(p.phiError, true).c_str());
        out << b;
    }
}

namespace
{
using nlohmann::json;

json number(double v)
{
    return std::isfinite(v) ? json(v) : json(nullptr);
}

json summaryJson(const ErrorSummary& s, double tolerance)
{
    return {{"count", s.count},           {"medianError", number(s.median)}, {"medianAbsError", number(s.medianAbs)},
            {"maxAbsError", number(s.maxAbs)}, {"tolerance", tolerance},       {"withinTolerance", s.withinTolerance}};
}

json tableJson(const PredictionTable& t)
{
    json groups = json::object();
    for (const GroupSummary& g : t.groups)
        groups[g.group] = {{"p", summaryJson(g.p, pTolerance)}, {"eta", summaryJson(g.eta, etaTolerance)},
                           {"phi", summaryJson(g.phi, phiTolerance)}};
    json states = json::array();
    for (std::size_t i = 0; i < t.states.size(); ++i)
    {
        const StatePrediction& s = t.states[i];
        states.push_back({{"mu", s.state.mu},
                          {"phi", s.state.phi},
                          {"gammaHat", s.state.gammaHat},
                          {"source", s.state.source},
                          {"regime", regimeName(t.regimes[i])},
                          {"pHat", s.state.pHat},
                          {"pHatErr", number(s.state.pHatErr)},
                          {"pModel", s.pModel},
                          {"pError", s.pError},
                          {"eta", number(s.state.eta)},
                          {"etaModel", number(s.etaModel)},
                          {"etaError", number(s.etaError)},
                          {"phiModel", number(s.phiModel)},
                          {"phiError", number(s.phiError)}});
    }
    return {{"label", t.label}, {"summary", groups}, {"states", states}};
}

json constantsJson(const ModelConstants& c)
{
    json j;
    for (const char* name : modelConstantNames) j[name] = constantByName(c, name);
    return j;
}
}  // namespace

nlohmann::json validationToJson(const Validation& v)
{
    json j = {{"what", v.what},
            {"data", v.dataSource},
            {"statesRead", v.statesRead},
            {"leftOutByFriction", v.leftOutByFriction},
            {"leftOutByOverlap", v.leftOutByOverlap},
            {"notes", v.notes},
            {"tested", tableJson(v.tested)},
            {"paper", tableJson(v.paper)}};
    if (v.hasConstants)
    {
        j["tested"]["constants"] = constantsJson(v.constants);
        j["paper"]["constants"] = constantsJson(v.paperConstants);
    }
    return j;
}

}  // namespace granular::fit
