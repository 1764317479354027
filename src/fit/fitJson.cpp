#include "fitJson.hpp"

#include "coeffsDictionary.hpp"

#include "pressureLaw.hpp"
#include "stressRatioLaw.hpp"

#include <algorithm>
#include <cmath>

namespace granular::fit
{

namespace
{
using nlohmann::json;

// NaN is not JSON: not-fitted values become null.
json number(double v)
{
    return std::isfinite(v) ? json(v) : json(nullptr);
}

std::vector<double> logGrid(double lower, double upper, int points)
{
    std::vector<double> grid;
    for (int i = 0; i < points; ++i) grid.push_back(lower * std::pow(upper / lower, static_cast<double>(i) / (points - 1)));
    return grid;
}

json constantsJson(const ModelConstants& values, const ModelConstants& errors)
{
    json j;
    for (const char* name : modelConstantNames)
    {
        j[name] = {{"value", number(constantByName(values, name))}, {"standardError", number(constantByName(errors, name))}};
    }
    return j;
}

json fitStatistics(const LeastSquaresResult& r)
{
    return {{"points", r.points},
            {"parameters", r.names.size()},
            {"residualSumOfSquares", r.residualSumOfSquares},
            {"residualStandardDeviation", std::sqrt(r.residualVariance)},
            {"iterations", r.iterations},
            {"converged", r.converged}};
}

json isochoreCurves(const FrictionFit& f, const DataSet& states)
{
    json curves = json::array();
    if (states.rows.empty()) return curves;
    const std::vector<double> rates = distinctValues(states, &StateRow::gammaHat);
    const std::vector<double> grid = logGrid(rates.front() / 3.0, rates.back() * 3.0, 80);
    for (double phi : distinctValues(states, &StateRow::phi))
    {
        std::vector<double> p;
        for (double g : grid) p.push_back(blendedPressure(phi, g, f.constants));
        curves.push_back({{"phi", phi}, {"gammaHat", grid}, {"pHat", p}});
    }
    return curves;
}

// In collapsed variables p* = p/|dphi|^a, g* = gammaHat/|dphi|^b with
// a = exponentQS and b = a/exponentInt (4/3 for the paper's exponents) each side
// of phiC is one curve; evaluated at |dphi| = 0.01.
json collapseCurves(const ModelConstants& c)
{
    const double a = c.exponentQS, b = c.exponentQS / c.exponentInt, delta = 0.01;
    const std::vector<double> grid = logGrid(1e-4, 1e6, 120);
    json out = {{"a", a}, {"b", b}};
    for (const auto& [name, sign] : {std::pair<const char*, double>{"above", 1.0}, {"below", -1.0}})
    {
        std::vector<double> p;
        for (double g : grid) p.push_back(blendedPressure(c.phiC + sign * delta, g * std::pow(delta, b), c) / std::pow(delta, a));
        out[name] = {{"gammaHatStar", grid}, {"pStar", p}};
    }
    return out;
}

json etaHardCurve(const ModelConstants& c)
{
    const std::vector<double> grid = logGrid(1e-5, 10.0, 120);
    std::vector<double> eta;
    for (double I : grid) eta.push_back(etaHard(I, c));
    return {{"I", grid}, {"etaHard", eta}, {"etaS", c.etaS}};
}

json regimeMap(const ModelConstants& c)
{
    const std::vector<double> rates = logGrid(1e-7, 1.0, 57);
    std::vector<double> phis;
    for (int i = 0; i < 61; ++i) phis.push_back(c.phiC - 0.12 + 0.18 * i / 60.0);
    json rows = json::array();
    for (double phi : phis)
    {
        std::vector<int> line;
        for (double g : rates) line.push_back(static_cast<int>(regime(phi, g, c)));
        rows.push_back(line);
    }
    return {{"gammaHat", rates}, {"phi", phis}, {"regime", rows},
            {"names", {regimeName(Regime::quasiStatic), regimeName(Regime::intermediate), regimeName(Regime::inertial)}}};
}

json stateJson(const StateRow& row, const ModelConstants& c, bool withEta)
{
    const double model = blendedPressure(row.phi, row.gammaHat, c);
    const double I = inertialNumberOf(row);
    json j = {{"mu", row.mu}, {"phi", row.phi}, {"gammaHat", row.gammaHat}, {"pHat", row.pHat},
              {"pHatErr", number(row.pHatErr)}, {"pHatModel", model}, {"lnPResidual", std::log(row.pHat / model)},
              {"I", I}, {"sigmaPOverP", number(row.sigmaPOverP)}, {"Z", number(row.Z)},
              {"regime", regimeName(regime(row.phi, row.gammaHat, c))}, {"source", row.source}};
    if (withEta && std::isfinite(row.eta))
    {
        const double etaModel = stressRatio(I, row.gammaHat, c);
        j["eta"] = row.eta;
        j["etaErr"] = number(row.etaErr);
        j["etaModel"] = etaModel;
        j["etaResidual"] = row.eta - etaModel;
        j["etaStar"] = row.eta - c.etaS + etaSoft(row.gammaHat, c);  // paper's Fig. 6b
        j["etaStarModel"] = etaHard(I, c) - c.etaS;
    }
    return j;
}
}  // namespace

nlohmann::json fitToJson(const RheologyFit& fit, double reportMu, const WellPosedness& w)
{
    json j;
    j["source"] = fit.data.source;
    j["states"] = fit.data.rows.size();
    j["leftOutByOverlap"] = fit.leftOutByOverlap;
    j["settings"] = {{"lowRateMax", number(fit.settings.lowRateMax)},
                     {"freeExponents", fit.settings.pressure.freeExponents},
                     {"exponentsPerFriction", fit.settings.pressure.exponentsPerFriction},
                     {"weightByErrors", fit.settings.pressure.weightByErrors},
                     {"errorFloor", fit.settings.pressure.errorFloor},
                     {"rateCoefficientsPerFriction", fit.settings.pressure.rateCoefficientsPerFriction},
                     {"freePhiC", fit.settings.pressure.freePhiC},
                     {"freeBlendExponent", fit.settings.pressure.freeBlendExponent},
                     {"blendExponentPerFriction", fit.settings.pressure.blendExponentPerFriction},
                     {"denseInertial", fit.settings.pressure.denseInertial},
                     {"hardRateMax", fit.settings.stressRatio.hardRateMax},
                     {"jointStressRatio", fit.settings.stressRatio.joint},
                     {"fitSoftness", fit.settings.stressRatio.fitSoftness},
                     {"fitHardShape", fit.settings.stressRatio.fitHardShape},
                     {"maxOverlap", number(fit.settings.maxOverlap)}};
    j["reportMu"] = reportMu;
    json frictionsJson = json::array(), points = json::array(), isochores = json::array(), etaCurves = json::array();
    for (const FrictionFit& f : fit.byFriction)
    {
        json entry = {{"mu", f.mu}, {"constants", constantsJson(f.constants, f.errors)}};
        entry["phiC"] = {{"separatrix", {{"value", f.separatrix.phiC}, {"standardError", f.separatrix.standardError},
                                         {"highestInertialPhi", f.separatrix.highestInertialPhi},
                                         {"lowestQuasiStaticPhi", f.separatrix.lowestQuasiStaticPhi},
                                         {"insideBracket", f.separatrix.insideBracket},
                                         {"profileRange", {f.separatrix.profileLower, f.separatrix.profileUpper}},
                                         {"atMeasuredPhi", f.separatrix.atMeasuredPhi}}},
                         {"used", {{"value", f.phiC}, {"standardError", f.phiCError}, {"method", f.phiCMethod}}}};
        if (f.hasCrossing)
            entry["phiC"]["slopeCrossing"] = {{"value", f.crossing.phiC}, {"standardError", f.crossing.standardError},
                                              {"phiBelow", f.crossing.phiBelow}, {"slopeBelow", f.crossing.slopeBelow},
                                              {"phiAbove", f.crossing.phiAbove}, {"slopeAbove", f.crossing.slopeAbove},
                                              {"crossings", f.crossing.crossings}, {"method", f.crossing.method}};
        else
            entry["phiC"]["slopeCrossing"] = {{"problem", f.crossingProblem}};
        if (f.hasPeak)
        {
            entry["phiC"]["fluctuationPeak"] = {{"value", f.peak.phiPeak}, {"standardError", f.peak.standardError},
                                                {"gammaHat", f.peak.gammaHat}, {"points", f.peak.points}};
        }
        else
        {
            entry["phiC"]["fluctuationPeak"] = {{"problem", f.peakProblem}};
        }
        frictionsJson.push_back(entry);
        const DataSet states = withFriction(fit.data, f.mu);
        for (const StateRow& row : states.rows) points.push_back(stateJson(row, f.constants, fit.hasStressRatio));
        isochores.push_back({{"mu", f.mu}, {"phiC", f.constants.phiC}, {"lines", isochoreCurves(f, states)},
                             {"collapse", collapseCurves(f.constants)}});
        json eta = etaHardCurve(f.constants);
        eta["mu"] = f.mu;
        etaCurves.push_back(eta);
    }
    j["frictions"] = frictionsJson;
    j["pressureFit"] = fitStatistics(fit.pressure.fit);
    if (fit.hasStressRatio)
    {
        j["stressRatioFit"] = {{"hard", fitStatistics(fit.stressRatio.hard)}};
        if (fit.settings.stressRatio.fitSoftness) j["stressRatioFit"]["soft"] = fitStatistics(fit.stressRatio.soft);
        if (fit.stressRatio.joint) j["stressRatioFit"]["joint"] = fitStatistics(fit.stressRatio.all);
    }
    else
    {
        j["stressRatioFit"] = {{"problem", fit.stressRatioProblem}};
    }
    const ModelConstants& reported = fit.friction(reportMu).constants;
    json ranges = json::array();
    for (const Interval& i : w.rateWeakening) ranges.push_back({i.lower, i.upper});
    j["wellPosedness"] = {{"wellPosedLower", w.wellPosed.lower}, {"wellPosedUpper", w.wellPosed.upper},
                          {"searchedI", {w.minI, w.maxI}}, {"rateWeakeningPHat", w.pHat}, {"rateWeakening", ranges}};
    j["points"] = points;
    j["curves"] = {{"isochores", isochores},
                   {"etaHard", etaCurves},
                   {"regimeMap", regimeMap(reported)},
                   {"barker", {{"I", w.curveI}, {"C", w.curveC}}}};
    return j;
}

}  // namespace granular::fit
