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
    out << ".\nAll values in the paper's units (pHat = p d/k, gammaHat = gammaDot d/sqrt(k/(rho_s d))); "
           "standard errors (1 sigma) from the Jacobian of each least-squares fit, s^2 (J^T J)^-1.\n\n";

    out << "## Critical volume fraction (Table I)\n\n"
        << "Separatrix: the blended pressure law fitted to ln pHat with phiC, alphaQS, alphaInert, alphaInt free "
           << (std::isfinite(fit.settings.lowRateMax) ? "(states with gammaHat <= " + formatted(fit.settings.lowRateMax) + ")" : "(all states)")
        << "; the bracket is the highest isochore "
           "whose pressure grows faster than gammaHat^1/2 at its two lowest rates and the lowest that grows slower. "
           "Peak: vertex of a parabola through ln(sigma_p/p) near its maximum at the lowest rate (the paper finds it "
           "slightly below phiC). The separatrix error is the larger of the Jacobian's and half the range of phiC over "
           "which the profiled cost stays within s^2 of its minimum.\n\n"
        << "| mu | phiC separatrix | bracket | phiC from sigma_p/p peak | paper (Table I) | separatrix − paper |\n"
        << "|---|---|---|---|---|---|\n";
    for (const FrictionFit& f : fit.byFriction)
    {
        const std::string paper = paperValue(tableIPhiC, f.mu);
        out << "| " << f.mu << " | " << withError(f.separatrix.phiC, f.separatrix.standardError) << " | "
            << formatted(f.separatrix.highestInertialPhi) << " – " << formatted(f.separatrix.lowestQuasiStaticPhi)
            << (f.separatrix.highestInertialPhi > f.separatrix.lowestQuasiStaticPhi ? " (**inverted**: isochores out of order)"
                : f.separatrix.insideBracket ? "" : " (**fit outside**)")
            << (f.separatrix.atMeasuredPhi ? " (**at a measured phi**: cusp of the cost)" : "") << " | "
            << (f.hasPeak ? withError(f.peak.phiPeak, f.peak.standardError) + " (gammaHat " + formatted(f.peak.gammaHat, 2) + ")"
                          : "— (" + f.peakProblem + ")")
            << " | " << paper << " | "
            << (paper == "—" ? "—" : formatted(f.separatrix.phiC - std::stod(paper), 2)) << " |\n";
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
    out << "\nmu-independent (shared by all frictions):\n\n| constant | fitted | paper |\n|---|---|---|\n";
    for (const char* name : modelConstantNames)
    {
        const std::string entry = name;
        if (entry == "phiC" || entry == "etaS" || entry == "alphaQS") continue;
        out << "| " << entry << " | " << withError(constantByName(first.constants, name), constantByName(first.errors, name))
            << " | " << formatted(constantByName(paper, name)) << " |\n";
    }

    out << "\n## Fit statistics\n\n| fit | points | parameters | residual s.d. | converged (iterations) |\n|---|---|---|---|---|\n"
        << statistics("pressure law, ln pHat", fit.pressure.fit);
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
