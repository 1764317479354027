#include "nonLocalChute.hpp"

#include "dimensionlessGroups.hpp"
#include "invalidParameter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace granular
{
namespace layerFlow
{

namespace
{
// The layer on its grid: depth, pressure and local fluidity per node.
struct Layer
{
    std::vector<double> z, pressure, localFluidity;
    // The pressure the source is evaluated at: the node's, except at the
    // surface, whose half cell [h - dz/2, h] carries on average p(dz/4): at p
    // = 0 itself any g > 0 has I = inf, which would make one node a sink of
    // fluidity and shift the stopping height by O(dz).
    std::vector<double> sourcePressure;
    double mu, dz;             // mu = r tan(theta)
    int first;                 // first unknown node: 1 with g = 0 at the base, 0 otherwise
    double baseSink;           // node 0's extra diagonal weight (times its face's coefficient): 2 dz / l_b
                               // (robin), else 0
};

void validate(const NonLocalChute& chute, int points)
{
    requirePositive("height", chute.height);
    requireInRange("angle", chute.angle, 0.0, 0.5 * M_PI);
    requirePositive("gravity", chute.gravity);
    requirePositive("bulk density", chute.bulkDensity);
    granular::validate(chute.nonLocal);
    granular::validate(chute.continuumPressure);
    granular::validate(chute.weakening);
    granular::validate(chute.amplitudeDependence, chute.nonLocal);
    if (chute.base == BaseFluidity::robin && !(chute.baseLength > 0.0))
        throw InvalidParameter("base length", chute.baseLength,
                               "(0, inf] grain diameters with a robin base (g = l_b dg/dz, l_b = base length x d)");
    if (points < 5) throw InvalidParameter("points", points, "[5, inf)");
}

Layer layer(const NonLocalChute& chute, int points, const Material& material, const ModelConstants& constants,
            const WellPosedForm* wellPosed)
{
    validate(chute, points);
    Layer l;
    l.mu = chuteStressRatio(chute);
    l.dz = chute.height / (points - 1);
    l.first = chute.base == BaseFluidity::zero && chute.nonLocal.amplitude > 0.0 ? 1 : 0;
    // g_-1 = g_1 - 2 dz g_0 / l_b: node 0 reads diffusion (2 g_1 - (2 + 2 dz / l_b) g_0).
    l.baseSink = chute.base == BaseFluidity::robin ? 2.0 * l.dz / (chute.baseLength * material.diameter) : 0.0;
    const double normalWeight = chute.bulkDensity * chute.gravity * std::cos(chute.angle);
    for (int i = 0; i < points; ++i)
    {
        const double z = i * l.dz;
        const double p = i == points - 1 ? 0.0 : normalWeight * (chute.height - z);
        const double g = localFluidity(l.mu, p, material, constants, wellPosed, chute.continuumPressure);
        if (std::isinf(g))
        {
            std::ostringstream os;
            os << "stress ratio " << l.mu << " at z = " << z
               << " exceeds the largest the law can carry: no steady flow";
            throw std::domain_error(os.str());
        }
        l.z.push_back(z);
        l.pressure.push_back(p);
        l.localFluidity.push_back(g);
        l.sourcePressure.push_back(i == points - 1 ? 0.25 * normalWeight * l.dz : p);
    }
    return l;
}

// Diffusion weights of node i's neighbours and of itself (times
// `diffusion`): the mirrored ghost doubles the inner neighbour (the surface,
// and node 0 of a zero-gradient or robin base, whose ghost also adds
// baseSink to the diagonal); with g = 0 at the base node 0 is not an unknown
// and its weight multiplies g_0 = 0.
void neighbours(const Layer& l, int i, double& lower, double& upper, double& self)
{
    const int last = static_cast<int>(l.z.size()) - 1;
    lower = i == last ? 2.0 : (i == 0 ? 0.0 : 1.0);
    upper = i == last ? 0.0 : (i == 0 ? 2.0 : 1.0);
    self = i == 0 ? 2.0 + l.baseSink : 2.0;
}

// The diffusion coefficient (times 1 / dz^2) at every node and its slope in g:
// A^2 d^2 / dz^2 and 0 without a flow-dependent amplitude.
void nodeDiffusion(const NonLocalChute& chute, const Layer& l, const std::vector<double>& g, const Material& material,
                   std::vector<double>& value, std::vector<double>& slope)
{
    const double scale = 1.0 / (l.dz * l.dz);
    for (std::size_t i = 0; i < g.size(); ++i)
    {
        const FluidityDiffusion D = fluidityDiffusion(g[i], l.mu, l.sourcePressure[i], chute.nonLocal,
                                                      chute.amplitudeDependence, material, chute.continuumPressure);
        value[i] = D.value * scale;
        slope[i] = D.derivative * scale;
    }
}

// Node i's diffusion term (divergence form, a face's coefficient the mean of
// its nodes'; with a constant coefficient the second difference of
// `neighbours`) and its derivatives in g_{i-1}, g_i, g_{i+1}.
struct DiffusionTerm
{
    double value, lower, self, upper;
};
DiffusionTerm diffusionTerm(const Layer& l, int i, const std::vector<double>& g, const std::vector<double>& D,
                            const std::vector<double>& dD)
{
    double wl, wu, self;
    neighbours(l, i, wl, wu, self);
    const int last = static_cast<int>(g.size()) - 1;
    const int below = std::max(i - 1, 0), above = std::min(i + 1, last);
    const double Dl = 0.5 * (D[below] + D[i]), Du = 0.5 * (D[i] + D[above]);
    const double gl = i > 0 ? g[i - 1] : 0.0, gu = i < last ? g[i + 1] : 0.0;
    const double sink = self - wl - wu;  // node 0's robin sink (times its face's coefficient)
    DiffusionTerm t;
    t.value = wl * Dl * (gl - g[i]) + wu * Du * (gu - g[i]) - sink * Du * g[i];
    t.lower = wl * (Dl + 0.5 * dD[below] * (gl - g[i]));
    t.upper = wu * (Du + 0.5 * dD[above] * (gu - g[i])) - sink * 0.5 * dD[above] * g[i];
    t.self = -wl * Dl - wu * Du - sink * Du + 0.5 * dD[i] * (wl * (gl - g[i]) + wu * (gu - g[i]) - sink * g[i]);
    return t;
}

// Solves the tridiagonal system (a sub, b diagonal, c super) for r in place.
void solveTridiagonal(std::vector<double>& a, std::vector<double>& b, std::vector<double>& c, std::vector<double>& r)
{
    const std::size_t n = b.size();
    for (std::size_t i = 1; i < n; ++i)
    {
        const double m = a[i] / b[i - 1];
        b[i] -= m * c[i - 1];
        r[i] -= m * r[i - 1];
    }
    r[n - 1] /= b[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) r[i] = (r[i] - c[i] * r[i + 1]) / b[i];
}

NonLocalProfile profileOf(const Layer& l, const std::vector<double>& g, const Material& material,
                          const ContinuumPressure& continuumPressure)
{
    NonLocalProfile out;
    Profile& p = out.profile;
    p.z = l.z;
    p.pressure = l.pressure;
    out.fluidity = g;
    out.localFluidity = l.localFluidity;
    p.velocity.assign(g.size(), 0.0);
    for (std::size_t i = 0; i < g.size(); ++i)
    {
        const double gammaDot = l.mu * g[i];
        const double pMean = meanPressure(l.pressure[i], continuumPressure);
        p.shearRate.push_back(gammaDot);
        p.inertialNumber.push_back(pMean > 0.0 ? inertialNumber(gammaDot, pMean, material) : 0.0);
        p.stressRatio.push_back(pMean > 0.0 ? l.mu : 0.0);
        if (i > 0) p.velocity[i] = p.velocity[i - 1] + 0.5 * (p.shearRate[i] + p.shearRate[i - 1]) * l.dz;
        out.flowing = out.flowing || g[i] > 0.0;
    }
    p.shearStressTop = 0.0;
    return out;
}
}  // namespace

bool chuteIsBistable(const NonLocalChute& chute)
{
    return chute.weakening.excess > 0.0 || chute.amplitudeDependence.restingAmplitude > 0.0;
}

double chuteStressRatio(const NonLocalChute& chute)
{
    return chute.continuumPressure.normalStressRatio * std::tan(chute.angle);
}

double chuteBaseLength(const NonLocalChute& chute)
{
    switch (chute.base)
    {
        case BaseFluidity::zero: return 0.0;
        case BaseFluidity::zeroGradient: return std::numeric_limits<double>::infinity();
        case BaseFluidity::robin:
            if (!(chute.baseLength > 0.0))
                throw InvalidParameter("base length", chute.baseLength, "(0, inf] grain diameters with a robin base");
            return chute.baseLength;
    }
    return 0.0;
}

double chuteStoppingHeight(const NonLocalChute& chute, const Material& material, const ModelConstants& constants)
{
    return stoppingHeight(chuteStressRatio(chute), chute.nonLocal, material, constants, chuteBaseLength(chute));
}

double chuteStoppingAngle(const NonLocalChute& chute, const Material& material, const ModelConstants& constants)
{
    return std::atan(stoppingStressRatio(chute.height, chute.nonLocal, material, constants, chuteBaseLength(chute))
                     / chute.continuumPressure.normalStressRatio);
}

namespace
{
// The number of eigenvalues >= 0 of the tridiagonal Jacobian (sub a, diagonal
// d, super c, a[k+1] c[k] > 0: similar to a symmetric matrix), by the signs
// of the pivots of its LDL^T factorisation (Sylvester's law of inertia).
int nonNegativeEigenvalues(const std::vector<double>& a, const std::vector<double>& d, const std::vector<double>& c)
{
    int count = 0;
    double q = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k)
    {
        q = k == 0 ? d[0] : d[k] - a[k] * c[k - 1] / q;
        if (q >= 0.0)
        {
            ++count;
            if (q == 0.0) q = 1e-300;  // a zero eigenvalue: counted; perturbed to go on
        }
    }
    return count;
}

NonLocalProfile solveSteady(const NonLocalChute& chute, int points, const Material& material,
                            const ModelConstants& constants, const WellPosedForm* wellPosed, double stepCap);
}  // namespace

NonLocalProfile nonLocalChute(const NonLocalChute& chute, int points, const Material& material,
                              const ModelConstants& constants, const WellPosedForm* wellPosed)
{
    if (!chuteIsBistable(chute)) return solveSteady(chute, points, material, constants, wellPosed, 1e12);
    // A bistable layer (rate weakening, or flow-dependent amplitude): Newton may end on an unstable state or
    // wander where the flowing branch has just vanished; then follow the pseudo-time dynamics with a bounded step.
    NonLocalProfile out;
    out.stable = false;
    try
    {
        out = solveSteady(chute, points, material, constants, wellPosed, 1e12);
    }
    catch (const std::runtime_error&)
    {
    }
    for (double cap = 10.0; !out.stable && cap >= 1e-2; cap *= 0.1)
        out = solveSteady(chute, points, material, constants, wellPosed, cap);
    if (!out.stable) throw std::runtime_error("non-local chute: the steady solve ended on an unstable state");
    return out;
}

namespace
{
NonLocalProfile solveSteady(const NonLocalChute& chute, int points, const Material& material,
                            const ModelConstants& constants, const WellPosedForm* wellPosed, double stepCap)
{
    const Layer l = layer(chute, points, material, constants, wellPosed);
    std::vector<double> g = l.localFluidity;
    if (chute.nonLocal.amplitude == 0.0) return profileOf(l, g, material, chute.continuumPressure);
    if (l.first == 1) g[0] = 0.0;

    const int n = points - l.first;
    double scale = 0.0;  // the source's magnitude: mu g_loc
    for (double x : l.localFluidity) scale = std::max(scale, l.mu * x);
    if (scale == 0.0) scale = 1.0;  // below the yield ratio: g = 0 solves it at once

    // Pseudo-transient continuation: (1/dtau - J) delta = F, dtau growing
    // with the residual's fall (switched evolution relaxation), so that the
    // iteration follows the time dynamics towards the stable branch and ends
    // as Newton's method.
    // stepCap (in units of 1 / max|ds/dg|) bounds dtau where the dynamics must be followed.
    double sourceRate = 0.0;
    double dtau = 1.0, previousNorm = 0.0;
    int iteration = 0;
    const int maxIterations = stepCap < 1e12 ? 20000 : 2000;
    std::vector<double> a(n), b(n), c(n), r(n), diagonal(n), D(points), dD(points);
    for (; iteration < maxIterations; ++iteration)
    {
        double norm = 0.0, largestDiffusion = 0.0;
        nodeDiffusion(chute, l, g, material, D, dD);
        for (int k = 0; k < n; ++k)
        {
            const int i = k + l.first;
            const DiffusionTerm t = diffusionTerm(l, i, g, D, dD);
            const FluiditySource s = fluiditySource(g[i], l.mu, l.sourcePressure[i], material, constants, wellPosed,
                                                    chute.continuumPressure, chute.weakening);
            r[k] = t.value + s.value;
            a[k] = -t.lower;
            diagonal[k] = -t.self - s.derivative;
            c[k] = -t.upper;
            norm = std::max(norm, std::fabs(r[k]));
            sourceRate = std::max(sourceRate, std::fabs(s.derivative));
            largestDiffusion = std::max(largestDiffusion, D[i]);
        }
        // Converged, to rounding: the second difference of g carries an error ~ diffusion eps g.
        const double largest = *std::max_element(g.begin(), g.end());
        if (norm < std::max(1e-12 * scale, 64.0 * 2.2e-16 * largestDiffusion * largest)) break;
        if (iteration > 0) dtau = std::min(dtau * std::min(previousNorm / norm, 2.0), 1e12);
        if (stepCap < 1e12) dtau = std::min(dtau, stepCap / std::max(sourceRate, 1e-12));
        previousNorm = norm;
        for (int k = 0; k < n; ++k) b[k] = 1.0 / dtau + diagonal[k];
        solveTridiagonal(a, b, c, r);
        for (int k = 0; k < n; ++k) g[k + l.first] = std::max(g[k + l.first] + r[k], 0.0);
    }
    if (iteration == maxIterations)
    {
        std::ostringstream os;
        os << "non-local chute: the steady fluidity did not converge (max residual / scale "
           << previousNorm / scale << " after " << maxIterations << " iterations)";
        throw std::runtime_error(os.str());
    }
    // The rest state is reached only asymptotically: a fluidity below 1e-9 of
    // the local one everywhere is that state (a flowing layer just above
    // h_stop carries far more).
    double largest = 0.0, largestLocal = 0.0;
    for (int i = 0; i < points; ++i)
    {
        largest = std::max(largest, g[i]);
        largestLocal = std::max(largestLocal, l.localFluidity[i]);
    }
    if (largest < 1e-9 * largestLocal) std::fill(g.begin(), g.end(), 0.0);
    NonLocalProfile out = profileOf(l, g, material, chute.continuumPressure);
    out.iterations = iteration;
    // Stability of the end state: the Jacobian at it. The Sturm count needs a[k+1] c[k] > 0 (the matrix
    // similar to a symmetric one): always so with a constant coefficient; with a flow-dependent amplitude
    // the slope terms could break it, and an end state whose inertia cannot be counted is not called stable.
    nodeDiffusion(chute, l, g, material, D, dD);
    bool symmetrisable = true;
    for (int k = 0; k < n; ++k)
    {
        const int i = k + l.first;
        const DiffusionTerm t = diffusionTerm(l, i, g, D, dD);
        const FluiditySource s = fluiditySource(g[i], l.mu, l.sourcePressure[i], material, constants, wellPosed,
                                                chute.continuumPressure, chute.weakening);
        a[k] = t.lower;
        diagonal[k] = s.derivative + t.self;
        c[k] = t.upper;
        if (k > 0 && !(a[k] * c[k - 1] > 0.0)) symmetrisable = false;
    }
    out.stable = symmetrisable && nonNegativeEigenvalues(a, diagonal, c) == 0;
    return out;
}
}  // namespace

double chuteStartingHeight(const NonLocalChute& chute, const Material& material, const ModelConstants& constants)
{
    const NonLocalConstants resting{restingAmplitude(chute.nonLocal, chute.amplitudeDependence)};
    return startingHeight(chuteStressRatio(chute), resting, material, constants, chute.weakening,
                          chuteBaseLength(chute));
}

double nonLocalChuteStoppingHeight(const NonLocalChute& chute, int points, const Material& material,
                                   const ModelConstants& constants, const WellPosedForm* wellPosed, double lower,
                                   double upper, double tolerance)
{
    requirePositive("lower", lower);
    if (!(upper > lower)) throw InvalidParameter("upper", upper, "(lower, inf)");
    requirePositive("tolerance", tolerance);
    NonLocalChute c = chute;
    // A layer whose steady solve does not converge (a stopping front creeping through a thick layer, or the
    // slow passage by a branch that has just vanished) is counted as stopping: no steady flowing state found.
    auto flows = [&](double h)
    {
        c.height = h;
        try
        {
            // At rest but unstable: Newton ended on the rest state above its threshold, where it is a
            // (repelling) steady state too; a flowing state exists there.
            const NonLocalProfile p = nonLocalChute(c, points, material, constants, wellPosed);
            return p.flowing || !p.stable;
        }
        catch (const std::runtime_error&)
        {
            if (!chuteIsBistable(c)) throw;
            return false;
        }
    };
    if (!flows(upper)) return std::numeric_limits<double>::infinity();
    if (flows(lower)) return lower;
    while (upper - lower > tolerance * lower)
    {
        const double mid = std::sqrt(lower * upper);
        (flows(mid) ? upper : lower) = mid;
    }
    return std::sqrt(lower * upper);
}

FluidityEvolution evolveNonLocalChute(const NonLocalChute& chute, const std::vector<double>& initialFluidity,
                                      double timeScale, double duration, int steps, const Material& material,
                                      const ModelConstants& constants, const WellPosedForm* wellPosed)
{
    const int points = static_cast<int>(initialFluidity.size());
    const Layer l = layer(chute, points, material, constants, wellPosed);
    requirePositive("time scale", timeScale);
    requirePositive("duration", duration);
    if (steps < 1) throw InvalidParameter("steps", steps, "[1, inf)");
    std::vector<double> g(points);
    for (int i = 0; i < points; ++i)
    {
        if (!(initialFluidity[i] >= 0.0)) throw InvalidParameter("initial fluidity", initialFluidity[i], "[0, inf)");
        g[i] = initialFluidity[i];
    }
    if (l.first == 1) g[0] = 0.0;
    const double dt = duration / steps, rate = timeScale / dt;  // t0 / dt
    const int n = points - l.first;
    std::vector<double> a(n), b(n), c(n), r(n), D(points), dD(points), noSlope(points, 0.0);
    FluidityEvolution out;
    auto record = [&](double t)
    {
        const NonLocalProfile p = profileOf(l, g, material, chute.continuumPressure);
        out.time.push_back(t);
        out.surfaceVelocity.push_back(p.profile.velocity.back());
        out.maximumFluidity.push_back(*std::max_element(g.begin(), g.end()));
    };
    record(0.0);
    for (int step = 1; step <= steps; ++step)
    {
        // (t0/dt - Sp) g' - div(D grad g') = t0/dt g + Su, D at the old g (lagged): an M-matrix, g' >= 0.
        nodeDiffusion(chute, l, g, material, D, dD);
        for (int k = 0; k < n; ++k)
        {
            const int i = k + l.first;
            const DiffusionTerm t = diffusionTerm(l, i, g, D, noSlope);
            const FluiditySource s = fluiditySource(g[i], l.mu, l.sourcePressure[i], material, constants, wellPosed,
                                                    chute.continuumPressure, chute.weakening);
            a[k] = -t.lower;
            b[k] = rate - t.self - s.implicitCoefficient;
            c[k] = -t.upper;
            r[k] = rate * g[i] + s.explicitPart;
        }
        solveTridiagonal(a, b, c, r);
        for (int k = 0; k < n; ++k) g[k + l.first] = std::max(r[k], 0.0);  // >= 0 already; rounding
        record(step * dt);
    }
    out.final = profileOf(l, g, material, chute.continuumPressure);
    return out;
}

}  // namespace layerFlow
}  // namespace granular
