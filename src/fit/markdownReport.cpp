#include "markdownReport.hpp"

#include "coeffsDictionary.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace granular::fit
{

namespace
{
std::string formatted(double v, int digits = 4)
{
    if (!std::isfinite(v)) return "—";
    char b[32];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

// The paper's value at a tabulated friction, or "—".
std::string paperValue(const double* table, double mu)
{
    for (int i = 0; i < tableIISize; ++i)
    {
        if (std::fabs(tableIIFriction[i] - mu) < 1e-9) return formatted(table[i]);
    }
    return "—";
}

std::string statistics(const char* what, const LeastSquaresResult& r)
{
    std::ostringstream os;
    os << "| " << what << " | " << r.points << " | " << r.names.size() << " | " << formatted(std::sqrt(r.residualVariance), 3)
       << " | " << (r.converged ? "yes" : "no") << " (" << r.iterations << ") |\n";
    return os.str();
}
}  // namespace

std::string withError(double value, double error)
{
    if (!std::isfinite(error) || error <= 0.0) return formatted(value) + " (fixed)";
    const int decimals = std::max(0, 1 - static_cast<int>(std::floor(std::log10(error))));
    char b[64];
    std::snprintf(b, sizeof b, "%.*f ± %.*f", decimals, value, decimals, error);
    return b;
}

void writeMarkdownReport(std::ostream& out, const RheologyFit& fit, double reportMu, const WellPosedness& w,
                         const std::vector<std::string>& plots)
{
    out << "# Fitted rheology (Chialvo, Sun & Sundaresan 2012 model)\n\n"
        << "Source: `" << fit.data.source << "`, " << fit.data.rows.size() << " states, friction coefficients:";
    for (double mu : fit.frictions) out << " " << mu;
    out << ".\n";
    if (fit.leftOutByOverlap > 0)
        out << fit.leftOutByOverlap << " further states have a mean overlap delta/d above " << formatted(fit.settings.maxOverlap)
            << " (the paper's bound, `--max-overlap`) and are left out.\n";
    out << "All values in the paper's units (pHat = p d/k, gammaHat = gammaDot d/sqrt(k/(rho_s d))); "
           "standard errors (1 sigma) from the Jacobian of each least-squares fit, s^2 (J^T J)^-1.\n\n";

    out << "## Critical volume fraction (Table I)\n\n"
        << "Slope crossing (the paper's separatrix, used by the model unless --phic-from-blend-fit): the exponent "
           "m = d ln pHat / d ln gammaHat of each isochore between its two lowest rates crosses 1/2 at phiC (exactly, "
           "in the blended law); the two neighbouring isochores that straddle 1/2 bracket phiC, and inside the "
           "bracket phiC comes from the blend fit restricted to the two lowest rates of the two isochores on each "
           "side (local blend fit), or from linear interpolation of m with the bracket width/sqrt(12) as error; the "
           "error is widened to cover every crossing if noise makes m cross 1/2 more than once. Blend fit: the blended pressure law fitted to ln pHat with phiC, alphaQS, alphaInert, "
           "alphaInt free "
        << (std::isfinite(fit.settings.lowRateMax) ? "(states with gammaHat <= " + formatted(fit.settings.lowRateMax) + ")" : "(all states)")
        << "; its error is the larger of the Jacobian's and half the range of phiC over which the profiled cost "
           "stays within s^2 of its minimum; it depends on how well the law's form fits away from phiC. Peak: "
           "vertex of a parabola through ln(sigma_p/p) near its maximum at the lowest rate (the paper finds it "
           "slightly below phiC).\n\n"
        << "| mu | phiC slope crossing | straddling isochores (m) | phiC blend fit | phiC from sigma_p/p peak | paper (Table I) | used − paper |\n"
        << "|---|---|---|---|---|---|---|\n";
    for (const FrictionFit& f : fit.byFriction)
    {
        const std::string paper = paperValue(tableIPhiC, f.mu);
        out << "| " << f.mu << " | ";
        if (f.hasCrossing)
        {
            out << withError(f.crossing.phiC, f.crossing.standardError) << " (" << f.crossing.method
                << (f.phiCMethod == "slope crossing" ? ", used)" : ")") << " | " << formatted(f.crossing.phiBelow) << " ("
                << formatted(f.crossing.slopeBelow, 3) << ") – " << formatted(f.crossing.phiAbove) << " ("
                << formatted(f.crossing.slopeAbove, 3) << ")"
                << (f.crossing.crossings > 1 ? " (**" + std::to_string(f.crossing.crossings) + " crossings**: noisy isochores)" : "");
        }
        else
        {
            out << "— (" << f.crossingProblem << ") | —";
        }
        out << " | " << withError(f.separatrix.phiC, f.separatrix.standardError)
            << (f.phiCMethod == "blend fit" ? " (used)" : "")
            << (f.separatrix.atMeasuredPhi ? " (**at a measured phi**: cusp of the cost)" : "") << " | "
            << (f.hasPeak ? withError(f.peak.phiPeak, f.peak.standardError) + " (gammaHat " + formatted(f.peak.gammaHat, 2) + ")"
                          : "— (" + f.peakProblem + ")")
            << " | " << paper << " | "
            << (paper == "—" ? "—" : formatted(f.phiC - std::stod(paper), 2)) << " |\n";
    }

    out << "\n## Model constants (Table II)\n\n"
        << "mu-dependent:\n\n| mu | etaS | paper | alphaQS | paper | phiC used |\n|---|---|---|---|---|---|\n";
    for (const FrictionFit& f : fit.byFriction)
    {
        out << "| " << f.mu << " | " << withError(f.constants.etaS, f.errors.etaS) << " | " << paperValue(tableIIEtaS, f.mu)
            << " | " << withError(f.constants.alphaQS, f.errors.alphaQS) << " | " << paperValue(tableIIAlphaQS, f.mu) << " | "
            << withError(f.constants.phiC, f.errors.phiC) << " |\n";
    }
    const ModelConstants paper = tableII(0.5);  // the mu-independent entries are the same for every mu
    const FrictionFit& first = fit.byFriction.front();
    if (fit.settings.pressure.rateCoefficientsPerFriction)
    {
        out << "\nalphaInt and alphaInert per friction (--per-mu-rate-coefficients):\n\n| mu | alphaInt | alphaInert |\n|---|---|---|\n";
        for (const FrictionFit& f : fit.byFriction)
            out << "| " << f.mu << " | " << withError(f.constants.alphaInt, f.errors.alphaInt) << " | "
                << withError(f.constants.alphaInert, f.errors.alphaInert) << " |\n";
    }
    if (fit.settings.pressure.exponentsPerFriction)
    {
        out << "\nExponents per friction (--per-mu-exponents):\n\n| mu | exponentQS | exponentInt | exponentInert |\n"
               "|---|---|---|---|\n";
        for (const FrictionFit& f : fit.byFriction)
            out << "| " << f.mu << " | " << withError(f.constants.exponentQS, f.errors.exponentQS) << " | "
                << withError(f.constants.exponentInt, f.errors.exponentInt) << " | "
                << withError(f.constants.exponentInert, f.errors.exponentInert) << " |\n";
    }
    if (fit.settings.pressure.blendExponentPerFriction)
    {
        out << "\nblendExponent per friction (--per-mu-blend-exponent):\n\n| mu | blendExponent |\n|---|---|\n";
        for (const FrictionFit& f : fit.byFriction)
            out << "| " << f.mu << " | " << withError(f.constants.blendExponent, f.errors.blendExponent) << " |\n";
    }
    out << "\nmu-independent (shared by all frictions" << (fit.settings.pressure.rateCoefficientsPerFriction
                                                           ? "; alphaInt and alphaInert: the first mu's, see above" : "")
        << (fit.settings.pressure.blendExponentPerFriction ? "; blendExponent: the first mu's, see above" : "")
        << (fit.settings.pressure.exponentsPerFriction ? "; the exponents: the first mu's, see above" : "")
        << "):\n\n| constant | fitted | paper |\n|---|---|---|\n";
    for (const char* name : modelConstantNames)
    {
        const std::string entry = name;
        if (entry == "phiC" || entry == "etaS" || entry == "alphaQS") continue;
        out << "| " << entry << " | " << withError(constantByName(first.constants, name), constantByName(first.errors, name))
            << " | " << formatted(constantByName(paper, name)) << " |\n";
    }

    out << "\n## Fit statistics\n\n| fit | points | parameters | residual s.d. | converged (iterations) |\n|---|---|---|---|---|\n"
        << statistics(fit.settings.pressure.weightByErrors ? "pressure law, ln pHat / its error (--weight-by-errors)"
                                                           : "pressure law, ln pHat",
                      fit.pressure.fit);
    if (fit.hasStressRatio)
    {
        out << statistics("etaHard, low-rate states", fit.stressRatio.hard);
        if (fit.settings.stressRatio.fitSoftness) out << statistics("etaSoft, all states", fit.stressRatio.soft);
        else out << "| etaSoft | — | — | — | not fitted: gammaHat0, alpha2, beta2 fixed (--fix-softness) |\n";
        if (fit.stressRatio.joint) out << statistics("stress ratio joint (reported errors)", fit.stressRatio.all);
    }
    else
    {
        out << "\nStress ratio: " << fit.stressRatioProblem << "\n";
    }

    out << "\n## Well-posedness of the fitted law (mu = " << reportMu << ")\n\n" << describeWellPosedness(w) << "\n";
    if (!plots.empty())
    {
        out << "## Plots\n\n";
        for (const std::string& p : plots) out << "![" << p << "](" << p << ")\n\n";
    }
}

}  // namespace granular::fit
