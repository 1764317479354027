// The non-local (granular fluidity) extension: local limit, yield ratio,
// linearisations, boundedness, and the stopping height of a uniform layer
// against its closed form worked by hand.
#include "nonLocalFluidity.hpp"

#include "dimensionlessGroups.hpp"
#include "invalidParameter.hpp"
#include "localRheology.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace granular;

namespace
{
constexpr double pi = 3.14159265358979323846;
const Material glass{1e-3, 2500.0, 7e7};
const Material softGrains{1e-3, 2500.0, 2568.0};  // the DEM chain's K = 2e5

// The law in the forms a solver can select: hard paper's, paper's with
// softness, well-posed with softness.
struct Form
{
    std::string name;
    ModelConstants constants;
    bool wellPosed;
};
std::vector<Form> forms()
{
    ModelConstants hard = tableII(0.5);
    hard.alpha2 = 0.0;
    return {{"paper, hard", hard, false}, {"paper, soft", tableII(0.5), false}, {"wellPosed, soft", tableII(0.5), true}};
}

struct Law
{
    ModelConstants constants;
    WellPosedForm form;
    bool wellPosed;
    const WellPosedForm* pointer() const { return wellPosed ? &form : nullptr; }
};
Law law(const Form& f)
{
    Law l{f.constants, {}, f.wellPosed};
    if (f.wellPosed) l.form = wellPosedForm(f.constants);
    return l;
}

template<class F>
void expectInvalid(F f, const std::string& name)
{
    try
    {
        f();
        ADD_FAILURE() << "accepted: " << name;
    }
    catch (const InvalidParameter& e)
    {
        EXPECT_EQ(e.name(), name);
    }
}

// D(g) at each pressure, for fluidities 0 to 1e6 /s and stress ratios 0 to 2:
// no division by zero, invalid operation or overflow, finite, within [low, high].
void expectFiniteDiffusion(const NonLocalConstants& a, const FlowDependentAmplitude& on,
                           std::initializer_list<double> pressures, double low, double high)
{
    for (double p : pressures)
        for (double g : {0.0, 1e-300, 1.0, 1e6})
            for (double mu : {0.0, 0.45, 2.0})
            {
                std::feclearexcept(FE_ALL_EXCEPT);
                const FluidityDiffusion t = fluidityDiffusion(g, mu, p, a, on, glass);
                EXPECT_EQ(std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW), 0) << p << " " << g << " " << mu;
                EXPECT_TRUE(std::isfinite(t.value) && std::isfinite(t.derivative)) << p << " " << g << " " << mu;
                EXPECT_GE(t.value, low * (1 - 1e-12));
                EXPECT_LE(t.value, high * (1 + 1e-12));
            }
}
}  // namespace

// The homogeneous steady state of the fluidity equation is the local law:
// s(g_loc) = 0, and mu g_loc is the shear rate at which the law (evaluated
// forward, through localState) carries mu, to 1e-10.
TEST(NonLocalFluidity, LocalFluidityIsTheLawsInverse)
{
    int finite = 0;
    for (const Form& f : forms())
        for (const Material& m : {glass, softGrains})
        {
            const Law l = law(f);
            for (double p : {1.0, 100.0, 1e4, 1e6})
                for (double excess : {1e-3, 0.01, 0.05, 0.1, 0.2, 0.3})
                {
                    const double mu = nonLocalYieldRatio(l.constants) + excess;
                    const double g = localFluidity(mu, p, m, l.constants, l.pointer());
                    ASSERT_GT(g, 0.0) << f.name << " p " << p << " mu " << mu;
                    if (std::isinf(g)) continue;  // mu above what the law carries at this pressure (softness)
                    ++finite;
                    const LocalState state = localState(mu * g, p, m, l.constants, l.pointer());
                    EXPECT_NEAR(state.eta, mu, 1e-10 * mu) << f.name << " p " << p << " mu " << mu;
                    const FluiditySource s = fluiditySource(g, mu, p, m, l.constants, l.pointer());
                    EXPECT_LT(std::fabs(s.value), 1e-10 * mu * g) << f.name << " p " << p << " mu " << mu;
                }
        }
    EXPECT_GT(finite, 130);  // of 144: only the softest, most loaded states cannot carry mu
}

// With the continuum's p read as sigma_zz (normalStressRatio r), the law is
// evaluated at p / r.
TEST(NonLocalFluidity, NormalStressRatioEvaluatesTheLawAtPOverR)
{
    const ModelConstants c = tableII(0.5);
    ContinuumPressure r;
    r.normalStressRatio = 1.05;
    const double mu = 0.45;
    EXPECT_DOUBLE_EQ(localFluidity(mu, 1050.0, glass, c, nullptr, r), localFluidity(mu, 1000.0, glass, c));
    EXPECT_DOUBLE_EQ(fluiditySource(3.0, mu, 1050.0, glass, c, nullptr, r).value,
                     fluiditySource(3.0, mu, 1000.0, glass, c).value);
}

// A -> 0: the steady fluidity of a layer with a varying pressure (periodic,
// so without boundary layers) is the local law's to 1e-10, solved with the
// core's source and diffusivity by Newton on a finite-difference grid.
TEST(NonLocalFluidity, VanishingAmplitudeReturnsTheLocalLaw)
{
    for (const Form& f : forms())
    {
        const Law l = law(f);
        const int n = 200;
        const double length = 0.02, dz = length / n, mu = 0.45;
        std::vector<double> p(n), gLoc(n);
        for (int i = 0; i < n; ++i)
        {
            p[i] = 300.0 * (1.0 + 0.5 * std::sin(2.0 * pi * i / n));
            gLoc[i] = localFluidity(mu, p[i], glass, l.constants, l.pointer());
        }
        for (double amplitude : {1e-2, 1e-6})
        {
            const double D = fluidityDiffusivity({amplitude}, glass) / (dz * dz);
            std::vector<double> g = gLoc;
            for (double& x : g) x *= 1.3;  // start away from the answer
            for (int iteration = 0; iteration < 100; ++iteration)
            {
                // Periodic: solve the cyclic system by a few Gauss-Seidel sweeps of the Newton step.
                std::vector<double> residual(n), diagonal(n), step(n, 0.0);
                double norm = 0.0;
                for (int i = 0; i < n; ++i)
                {
                    const FluiditySource s = fluiditySource(g[i], mu, p[i], glass, l.constants, l.pointer());
                    residual[i] = D * (g[(i + n - 1) % n] - 2.0 * g[i] + g[(i + 1) % n]) + s.value;
                    diagonal[i] = -2.0 * D + s.derivative;
                    norm = std::max(norm, std::fabs(residual[i]) / gLoc[i]);
                }
                if (norm < 1e-14) break;
                for (int sweep = 0; sweep < 200; ++sweep)
                    for (int i = 0; i < n; ++i)
                        step[i] = -(residual[i] + D * (step[(i + n - 1) % n] + step[(i + 1) % n])) / diagonal[i];
                for (int i = 0; i < n; ++i) g[i] = std::max(g[i] + step[i], 0.0);
            }
            double worst = 0.0;
            for (int i = 0; i < n; ++i) worst = std::max(worst, std::fabs(g[i] / gLoc[i] - 1.0));
            if (amplitude < 1e-3)
                EXPECT_LT(worst, 1e-10) << f.name;
            else  // the non-local correction is O((A d / L)^2): visible at A = 1e-2, so the test can see it
                EXPECT_GT(worst, 1e-10) << f.name;
        }
    }
}

// Below the yield ratio mu_s = etaS the local fluidity is zero for every
// form, also for the well-posed one, whose own inverse creeps there.
TEST(NonLocalFluidity, NoLocalFluidityBelowTheYieldRatio)
{
    for (const Form& f : forms())
    {
        const Law l = law(f);
        const double muS = l.constants.etaS;
        EXPECT_EQ(nonLocalYieldRatio(l.constants), muS);
        for (double mu : {0.0, 0.1, muS - 1e-3, muS})
        {
            EXPECT_EQ(localFluidity(mu, 1000.0, glass, l.constants, l.pointer()), 0.0) << f.name << " mu " << mu;
            for (double g : {1e-6, 1.0, 1e3})
            {
                // At mu_s itself etaG = mu_s wherever the law is at or below it: s = 0 there.
                const double value = fluiditySource(g, mu, 1000.0, glass, l.constants, l.pointer()).value;
                if (mu < muS)
                    EXPECT_LT(value, 0.0) << f.name << " mu " << mu << " g " << g;
                else
                    EXPECT_LE(value, 0.0) << f.name << " mu " << mu << " g " << g;
            }
        }
        EXPECT_EQ(localFluidity(muS + 0.05, 0.0, glass, l.constants, l.pointer()), 0.0) << f.name;
    }
    const ModelConstants c = tableII(0.5);
    const WellPosedForm form = wellPosedForm(c);
    EXPECT_TRUE(solveInertialNumber(c.etaS - 0.05, dimensionlessPressure(1000.0, glass), c, &form).flowing)
        << "the well-posed law creeps below etaS: the choice of mu_s matters";
    // Above the largest stress ratio the law carries there is no local steady state.
    EXPECT_TRUE(std::isinf(localFluidity(c.etaS + c.alpha1 + 0.01, 1000.0, glass, c)));
}

// The linearisation at g = 0 is (mu - mu_s) g, independent of the pressure:
// what makes the stopping height independent of the depth profile of p. (At
// p = 0 itself any g > 0 has I = inf: the law is at etaS + alpha1 there, so
// only g = 0 is checked at p = 0.)
TEST(NonLocalFluidity, SlopeAtRestIsTheExcessStressRatio)
{
    for (const Form& f : forms())
    {
        const Law l = law(f);
        for (double p : {0.0, 1.0, 1e3, 1e6})
            for (double mu : {0.2, 0.39, 0.45, 0.6})
            {
                const FluiditySource s = fluiditySource(0.0, mu, p, glass, l.constants, l.pointer());
                EXPECT_EQ(s.value, 0.0);
                EXPECT_NEAR(s.derivative, mu - l.constants.etaS, 1e-12) << f.name << " p " << p;
                const double tiny = 1e-9;  // 1/s: I ~ 1e-9 or less, where eta - etaS ~ I^beta1 is negligible
                if (p == 0.0) continue;
                EXPECT_NEAR(fluiditySource(tiny, mu, p, glass, l.constants, l.pointer()).value / tiny,
                            mu - l.constants.etaS, 1e-6)
                    << f.name << " p " << p << " mu " << mu;
            }
    }
}

// For the linear law eta = mu_s + b I the source is Kamrin & Henann's
// -(mu_s - mu) g - b mu sqrt(rho_s d^2 / p) g^2: the hard law with beta1 = 1
// at I << I0 is that law with b = alpha1 / I0.
TEST(NonLocalFluidity, ReducesToKamrinHenannForALinearLaw)
{
    ModelConstants c = tableII(0.5);
    c.alpha2 = 0.0;
    c.beta1 = 1.0;
    const double b = c.alpha1 / c.I0, p = 1000.0, mu = 0.45;
    for (double g : {1e-3, 1e-2, 1e-1})  // I = mu g d sqrt(rho_s / p) <= 7e-5
    {
        const double expected =
            -(c.etaS - mu) * g - b * mu * std::sqrt(glass.solidDensity * glass.diameter * glass.diameter / p) * g * g;
        const double I = mu * g * glass.diameter * std::sqrt(glass.solidDensity / p);
        const double s = fluiditySource(g, mu, p, glass, c).value;
        // eta - mu_s = alpha1 I/(I0 + I) = b I (1 - I/I0 + ...): relative difference ~ I/I0 in the g^2 term.
        EXPECT_NEAR(s, expected, 2.0 * (I / c.I0) * b * I * g + 1e-15 * g) << "g " << g;
    }
}

// derivative is ds/dg (against central differences of value).
TEST(NonLocalFluidity, DerivativeMatchesFiniteDifferences)
{
    for (const Form& f : forms())
        for (const Material& m : {glass, softGrains})
        {
            const Law l = law(f);
            for (double p : {10.0, 1e3, 1e5})
                for (double mu : {0.3, 0.42, 0.5, 0.7})
                    for (double g : {1e-3, 0.1, 3.0, 30.0, 300.0})
                    {
                        const double h = 1e-6 * g;
                        const double up = fluiditySource(g + h, mu, p, m, l.constants, l.pointer()).value;
                        const double down = fluiditySource(g - h, mu, p, m, l.constants, l.pointer()).value;
                        const FluiditySource s = fluiditySource(g, mu, p, m, l.constants, l.pointer());
                        const double eta = fluidityStressRatio(g, mu, p, m, l.constants, l.pointer());
                        // Where etaG = max(eta, mu_s) has its kink the difference is one-sided: skip it.
                        if (std::fabs(eta - l.constants.etaS) < 1e-6) continue;
                        EXPECT_NEAR(s.derivative, (up - down) / (2.0 * h), 1e-6 * (std::fabs(s.derivative) + mu))
                            << f.name << " p " << p << " mu " << mu << " g " << g;
                    }
        }
}

// g >= 0 for any input: Su >= 0, Sp <= 0, Su + Sp g = s(g), so an implicit
// update of a point from any g_old >= 0 stays >= 0; never a trap or NaN.
TEST(NonLocalFluidity, BoundedLinearisationForAnyInput)
{
    std::mt19937_64 random(27);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const Form& f : forms())
        for (const Material& m : {glass, softGrains})
        {
            const Law l = law(f);
            for (int trial = 0; trial < 3000; ++trial)
            {
                const double g = trial % 10 == 0 ? -std::pow(10.0, 6.0 * unit(random) - 3.0)
                                                 : (trial % 10 == 1 ? 0.0 : std::pow(10.0, 16.0 * unit(random) - 8.0));
                const double mu = trial % 7 == 0 ? 0.0 : 1.5 * unit(random);
                const double p = trial % 11 == 0 ? -10.0 : (trial % 13 == 0 ? 0.0 : std::pow(10.0, 14.0 * unit(random) - 6.0));
                std::feclearexcept(FE_ALL_EXCEPT);
                const FluiditySource s = fluiditySource(g, mu, p, m, l.constants, l.pointer());
                const double dt = std::pow(10.0, 8.0 * unit(random) - 4.0);  // dt / t0
                const double updated = (std::max(g, 0.0) + dt * s.explicitPart) / (1.0 - dt * s.implicitCoefficient);
                EXPECT_EQ(std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW), 0)
                    << f.name << " g " << g << " mu " << mu << " p " << p;
                ASSERT_TRUE(std::isfinite(s.value) && std::isfinite(s.derivative)) << f.name;
                EXPECT_GE(s.explicitPart, 0.0) << f.name << " g " << g << " mu " << mu << " p " << p;
                EXPECT_LE(s.implicitCoefficient, 0.0) << f.name << " g " << g << " mu " << mu << " p " << p;
                EXPECT_NEAR(s.explicitPart + s.implicitCoefficient * std::max(g, 0.0), s.value,
                            1e-12 * (std::fabs(s.explicitPart) + std::fabs(s.value)) + 1e-300);
                EXPECT_GE(updated, 0.0);
                EXPECT_TRUE(std::isfinite(updated));
            }
        }
}

// Repeated implicit updates of one point (any dt, from any start) converge
// to g_loc above the yield ratio and to 0 below it.
TEST(NonLocalFluidity, ImplicitUpdatesOfAPointConvergeToTheLocalFluidity)
{
    for (const Form& f : forms())
    {
        const Law l = law(f);
        for (double mu : {0.3, 0.45, 0.6})
            for (double start : {1e-6, 1.0, 1e3})
                for (double dt : {1.0, 100.0})
                {
                    const double p = 500.0;
                    double g = start;
                    for (int step = 0; step < 20000; ++step)
                    {
                        const FluiditySource s = fluiditySource(g, mu, p, glass, l.constants, l.pointer());
                        g = (g + dt * s.explicitPart) / (1.0 - dt * s.implicitCoefficient);
                    }
                    const double expected = localFluidity(mu, p, glass, l.constants, l.pointer());
                    EXPECT_NEAR(g, expected, 1e-9 * expected + 1e-12) << f.name << " mu " << mu << " start " << start;
                }
    }
}

// The closed form h_stop = (pi/2) A d / sqrt(mu - mu_s) by hand: A = 0.5,
// d = 1 mm, mu - mu_s = 0.04 gives pi 0.5e-3 / (2 0.2) = 3.9269908e-3 m.
TEST(NonLocalFluidity, StoppingHeightByHand)
{
    const ModelConstants c = tableII(0.5);
    const NonLocalConstants a{0.5};
    EXPECT_NEAR(stoppingHeight(c.etaS + 0.04, a, glass, c), 3.9269908e-3, 1e-10);
    EXPECT_NEAR(stoppingStressRatio(3.9269908e-3, a, glass, c), c.etaS + 0.04, 1e-8);
    EXPECT_TRUE(std::isinf(stoppingHeight(c.etaS, a, glass, c)));
    EXPECT_TRUE(std::isinf(stoppingHeight(c.etaS - 0.1, a, glass, c)));
    EXPECT_EQ(stoppingHeight(c.etaS + 0.04, {0.0}, glass, c), 0.0);
}

// The linear stability threshold of a uniform layer on a rough base (g = 0)
// with a free surface (dg/dz = 0), found numerically from the core's
// linearisation (s'(0) and A^2 d^2) on a grid of 400 points, against the
// closed form worked by hand: the discrete operator A^2 d^2 D2 + s'(0) is
// stable iff all pivots of its negative are positive (it is similar to a
// symmetric matrix by a diagonal scaling, which leaves the pivots alone).
TEST(NonLocalFluidity, LinearStabilityThresholdOfAUniformLayer)
{
    for (const Form& f : forms())
    {
        const Law l = law(f);
        for (double excess : {0.01, 0.04, 0.1})
            for (double amplitude : {0.3, 0.8})
            {
                const double mu = l.constants.etaS + excess;
                auto stable = [&](double h)
                {
                    const int n = 400;  // unknowns g_1 .. g_n, g_0 = 0, ghost g_{n+1} = g_{n-1}
                    const double dz = h / n;
                    const double D = fluidityDiffusivity({amplitude}, glass) / (dz * dz);
                    double pivot = 0.0, previousUpper = 0.0;
                    for (int i = 1; i <= n; ++i)
                    {
                        const double z = i * dz, p = 1500.0 * 9.81 * (h - z);  // lithostatic, 0 at the surface
                        const double slope = fluiditySource(0.0, mu, p, glass, l.constants, l.pointer()).derivative;
                        const double diagonal = 2.0 * D - slope;  // of the negated operator
                        const double lower = i == n ? -2.0 * D : -D, upper = -D;
                        pivot = i == 1 ? diagonal : diagonal - lower * previousUpper / pivot;
                        if (!(pivot > 0.0)) return false;
                        previousUpper = upper;
                    }
                    return true;
                };
                const double expected = 0.5 * pi * amplitude * glass.diameter / std::sqrt(excess);  // by hand, above
                EXPECT_TRUE(stable(0.95 * expected)) << f.name;
                EXPECT_FALSE(stable(1.05 * expected)) << f.name;
                double lo = 0.5 * expected, hi = 2.0 * expected;
                for (int i = 0; i < 60; ++i) (stable(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
                EXPECT_NEAR(0.5 * (lo + hi), expected, 1e-5 * expected) << f.name << " excess " << excess;
                EXPECT_NEAR(stoppingHeight(mu, {amplitude}, glass, l.constants), expected, 1e-12 * expected);
            }
    }
}

// The Robin base g = l_b dg/dz, closed form (3) by hand: A = 0.5, d = 1 mm,
// mu - mu_s = 0.04: xi = 0.5e-3 / 0.2 = 2.5e-3 m. l_b = xi (2.5 d): h_stop =
// xi atan(1) = (pi/4) xi = 1.9634954e-3 m; l_b = 1 d: xi atan(2.5) =
// 2.5e-3 x 1.19028995 = 2.9757249e-3 m. The limits: l_b = 0 is g = 0
// ((pi/2) xi), l_b -> 0 tends to it, l_b = inf has no stopping height.
TEST(NonLocalFluidity, StoppingHeightWithARobinBaseByHand)
{
    const ModelConstants c = tableII(0.5);
    const NonLocalConstants a{0.5};
    const double mu = c.etaS + 0.04;
    EXPECT_NEAR(stoppingHeight(mu, a, glass, c, 2.5), 1.9634954e-3, 1e-10);
    EXPECT_NEAR(stoppingHeight(mu, a, glass, c, 1.0), 2.9757249e-3, 1e-10);
    EXPECT_NEAR(stoppingStressRatio(1.9634954e-3, a, glass, c, 2.5), mu, 1e-8);
    EXPECT_NEAR(stoppingStressRatio(2.9757249e-3, a, glass, c, 1.0), mu, 1e-8);
    EXPECT_EQ(stoppingHeight(mu, a, glass, c, 0.0), stoppingHeight(mu, a, glass, c));
    EXPECT_NEAR(stoppingHeight(mu, a, glass, c, 1e-9), 3.9269908e-3, 1e-10);  // l_b -> 0: (pi/2) xi
    EXPECT_NEAR(stoppingStressRatio(3.9269908e-3, a, glass, c, 1e-9), mu, 1e-8);
    // l_b >> xi: h_stop -> xi^2 / l_b (2.5e-3^2 / 1 m = 6.25e-6 m at l_b = 1000 d)
    EXPECT_NEAR(stoppingHeight(mu, a, glass, c, 1000.0), 6.25e-6, 1e-10);
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(stoppingHeight(mu, a, glass, c, inf), 0.0);
    EXPECT_EQ(stoppingStressRatio(1e-3, a, glass, c, inf), c.etaS);
    EXPECT_TRUE(std::isinf(stoppingHeight(c.etaS - 0.01, a, glass, c, 2.5)));
    // h_stop decreases with l_b at every mu
    double previous = inf;
    for (double lb : {0.0, 0.1, 0.5, 1.0, 3.0, 10.0})
    {
        const double h = stoppingHeight(mu, a, glass, c, lb);
        EXPECT_LT(h, previous) << lb;
        previous = h;
    }
    expectInvalid([&] { stoppingHeight(mu, a, glass, c, -1.0); }, "baseLength");
    expectInvalid([&] { stoppingStressRatio(1e-3, a, glass, c, std::nan("")); }, "baseLength");
}

// The linear stability threshold with a Robin base, found numerically as
// above from the core's linearisation on 400 + 1 unknowns (g_0 an unknown,
// ghost g_-1 = g_1 - 2 dz g_0 / l_b), against the closed form worked by
// hand: the modes cos(k (h - z)) with cot(k h) = l_b k, h_stop = xi atan(xi
// / l_b).
TEST(NonLocalFluidity, LinearStabilityThresholdWithARobinBase)
{
    for (const Form& f : forms())
    {
        const Law l = law(f);
        for (double excess : {0.01, 0.1})
            for (double amplitude : {0.3, 0.8})
                for (double baseLength : {0.3, 2.0, 8.0})
                {
                    const double mu = l.constants.etaS + excess;
                    const double lb = baseLength * glass.diameter;
                    auto stable = [&](double h)
                    {
                        const int n = 400;  // unknowns g_0 .. g_n, ghost g_{n+1} = g_{n-1}
                        const double dz = h / n;
                        const double D = fluidityDiffusivity({amplitude}, glass) / (dz * dz);
                        double pivot = 0.0, previousUpper = 0.0;
                        for (int i = 0; i <= n; ++i)
                        {
                            const double z = i * dz, p = 1500.0 * 9.81 * (h - z);
                            const double slope =
                                fluiditySource(0.0, mu, p, glass, l.constants, l.pointer()).derivative;
                            const double diagonal = (i == 0 ? 2.0 + 2.0 * dz / lb : 2.0) * D - slope;
                            const double lower = i == n ? -2.0 * D : -D, upper = i == 0 ? -2.0 * D : -D;
                            pivot = i == 0 ? diagonal : diagonal - lower * previousUpper / pivot;
                            if (!(pivot > 0.0)) return false;
                            previousUpper = upper;
                        }
                        return true;
                    };
                    const double xi = amplitude * glass.diameter / std::sqrt(excess);
                    const double expected = xi * std::atan(xi / lb);  // by hand, above
                    EXPECT_TRUE(stable(0.95 * expected)) << f.name;
                    EXPECT_FALSE(stable(1.05 * expected)) << f.name;
                    double lo = 0.2 * expected, hi = 2.0 * expected;
                    for (int i = 0; i < 60; ++i) (stable(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
                    EXPECT_NEAR(0.5 * (lo + hi), expected, 1e-4 * expected)
                        << f.name << " excess " << excess << " l_b " << baseLength;
                    EXPECT_NEAR(stoppingHeight(mu, {amplitude}, glass, l.constants, baseLength), expected,
                                1e-12 * expected);
                }
    }
}

// The cooperativity length: A d / sqrt|mu - mu_s| away from mu_s, capped at
// A d / sqrt(floor) there, smooth and symmetric about mu_s.
TEST(NonLocalFluidity, CooperativityLengthByHandAndCapped)
{
    const ModelConstants c = tableII(0.5);
    const NonLocalConstants a{0.5};
    // 0.5 mm / sqrt(0.04) = 2.5 mm; the cap changes it by (1e-4/0.04)^2/4 = 1.6e-6.
    EXPECT_NEAR(cooperativityLength(c.etaS + 0.04, a, glass, c), 2.5e-3, 2e-6 * 2.5e-3);
    EXPECT_NEAR(cooperativityLength(c.etaS - 0.04, a, glass, c), 2.5e-3, 2e-6 * 2.5e-3);
    EXPECT_NEAR(cooperativityLength(c.etaS, a, glass, c), 0.5e-3 / std::sqrt(1e-4), 1e-12);
    EXPECT_NEAR(cooperativityLength(c.etaS, a, glass, c, 1e-2), 0.5e-3 / 0.1, 1e-12);
    EXPECT_EQ(cooperativityLength(c.etaS, {0.0}, glass, c), 0.0);
    double previous = cooperativityLength(c.etaS, a, glass, c);
    for (double excess = 1e-5; excess < 0.5; excess *= 1.5)
    {
        const double xi = cooperativityLength(c.etaS + excess, a, glass, c);
        EXPECT_LT(xi, previous);
        EXPECT_LE(xi, 0.5e-3 / std::sqrt(excess));
        previous = xi;
    }
}

// nu = p_mean / (rho g), capped as the local model's viscosity.
TEST(NonLocalFluidity, ViscosityOfTheFluidity)
{
    Regularisation r{1e-6, 1e-5, 10.0};
    EXPECT_NEAR(fluidityViscosity(2.0, 300.0, 1500.0, r), 300.0 / (1500.0 * 2.0), 1e-15);
    EXPECT_EQ(fluidityViscosity(0.0, 300.0, 1500.0, r), 10.0);
    EXPECT_EQ(fluidityViscosity(2.0, 0.0, 1500.0, r), 1e-5);
    EXPECT_EQ(fluidityViscosity(1e12, 300.0, 1500.0, r), 1e-5);
    ContinuumPressure half;
    half.normalStressRatio = 1.25;
    EXPECT_NEAR(fluidityViscosity(2.0, 300.0, 1500.0, r, half), 240.0 / 3000.0, 1e-15);
    r.capForm = CapForm::harmonic;
    EXPECT_NEAR(fluidityViscosity(2.0, 300.0, 1500.0, r), 1.0 / (1.0 / 0.1 + 1.0 / 10.0), 1e-15);
    EXPECT_EQ(fluidityViscosity(0.0, 300.0, 1500.0, r), 10.0);
    r.pressureMin = 30.0;
    EXPECT_NEAR(fluidityViscosity(2.0, 0.0, 1500.0, r), 1.0 / (1.0 / 0.01 + 1.0 / 10.0), 1e-15);
}

TEST(NonLocalFluidity, StressRatioAndFluidityOfAViscosity)
{
    // Hand values: rho nu gammaDot / p = 1500 * 0.01 * 4 / 300 = 0.2;
    // p / (rho nu) = 300 / (1500 * 0.01) = 20 1/s.
    EXPECT_NEAR(viscousStressRatio(0.01, 4.0, 300.0, 1500.0, 2.0), 0.2, 1e-15);
    EXPECT_EQ(viscousStressRatio(0.01, 4.0, 300.0, 1500.0, 0.15), 0.15);     // bounded
    EXPECT_EQ(viscousStressRatio(0.01, 4.0, 0.0, 1500.0, 2.0), 0.0);         // no contact pressure
    EXPECT_EQ(viscousStressRatio(0.01, 4.0, -5.0, 1500.0, 2.0), 0.0);
    EXPECT_EQ(viscousStressRatio(0.01, -4.0, 300.0, 1500.0, 2.0), 0.0);      // gammaDot < 0 as 0
    EXPECT_EQ(viscousStressRatio(10.0, 1e3, 1e-300, 1500.0, 2.0), 2.0);      // no overflow
    EXPECT_NEAR(viscosityFluidity(0.01, 300.0, 1500.0), 20.0, 1e-13);
    EXPECT_EQ(viscosityFluidity(0.0, 0.0, 1500.0), 0.0);
    ContinuumPressure r;
    r.normalStressRatio = 1.25;  // p_mean = 240 Pa
    EXPECT_NEAR(viscousStressRatio(0.01, 4.0, 300.0, 1500.0, 2.0, r), 0.25, 1e-15);
    EXPECT_NEAR(viscosityFluidity(0.01, 300.0, 1500.0, r), 16.0, 1e-13);
    // Round trip: the fluidity of the viscosity of a fluidity, inside the cap.
    const Regularisation cap{1e-6, 0.0, 10.0};
    for (double g : {1e-1, 1.0, 37.0, 1e3})
        EXPECT_NEAR(viscosityFluidity(fluidityViscosity(g, 250.0, 1500.0, cap), 250.0, 1500.0), g, 1e-12 * g);
    // gammaDot / mu of the local law at its own viscosity is its local fluidity.
    const ModelConstants c = tableII(0.5);
    const double gammaDot = 20.0, p = 150.0, rho = 1500.0;
    const Regularisation noCap{1e-9, 0.0, 1e9};
    const double nu = kinematicViscosity(gammaDot, p, rho, glass, c, noCap);
    const double mu = viscousStressRatio(nu, gammaDot, p, rho, 5.0);
    EXPECT_NEAR(viscosityFluidity(nu, p, rho), gammaDot / mu, 1e-12 * gammaDot / mu);
    EXPECT_NEAR(localFluidity(mu, p, glass, c), gammaDot / mu, 1e-8 * gammaDot / mu);
    expectInvalid([&] { viscousStressRatio(-1.0, 1.0, 1.0, 1.0, 1.0); }, "viscosity");
    expectInvalid([&] { viscousStressRatio(1.0, 1.0, 1.0, 1.0, std::numeric_limits<double>::infinity()); },
                  "maxStressRatio");
    expectInvalid([&] { viscosityFluidity(0.0, 100.0, 1500.0); }, "viscosity");
}

TEST(NonLocalFluidity, BadInputNamesTheArgument)
{
    const ModelConstants c = tableII(0.5);
    expectInvalid([&] { validate(NonLocalConstants{-0.1}); }, "amplitude");
    expectInvalid([&] { validate(NonLocalConstants{20.0}); }, "amplitude");
    expectInvalid([&] { localFluidity(-0.1, 100.0, glass, c); }, "stressRatio");
    expectInvalid([&] { localFluidity(0.5, std::nan(""), glass, c); }, "pressure");
    expectInvalid([&] { fluiditySource(std::nan(""), 0.5, 100.0, glass, c); }, "fluidity");
    expectInvalid([&] { fluiditySource(1.0, std::numeric_limits<double>::infinity(), 100.0, glass, c); },
                  "stressRatio");
    expectInvalid([&] { stoppingStressRatio(0.0, {0.5}, glass, c); }, "height");
    expectInvalid([&] { cooperativityLength(0.5, {0.5}, glass, c, 0.0); }, "stressRatioFloor");
    expectInvalid([&] { fluidityViscosity(1.0, 100.0, 0.0, Regularisation{1e-6, 0.0, 10.0}); }, "bulkDensity");
}

// The optional rate weakening (4): off (excess 0, whatever I_w) is today's
// law bit for bit; on, etaG gains exactly Delta exp(-I / I_w) with I worked by
// hand, the slope at rest drops by Delta, ds/dg matches central differences,
// the linearisation stays bounded, and h_start is the closed form at mu_s +
// Delta.
TEST(NonLocalFluidity, WeakeningOffIsTodaysLaw)
{
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const Form& f : forms())
    {
        const Law l = law(f);
        for (int i = 0; i < 300; ++i)
        {
            const double g = std::pow(10.0, -4.0 + 7.0 * unit(random)), mu = 0.8 * unit(random);
            const double p = i % 10 == 0 ? 0.0 : std::pow(10.0, 6.0 * unit(random));
            const FluiditySource a = fluiditySource(g, mu, p, softGrains, l.constants, l.pointer());
            for (double Iw : {1e-3, 0.5})
            {
                const FluiditySource b = fluiditySource(g, mu, p, softGrains, l.constants, l.pointer(), {},
                                                        RateWeakening{0.0, Iw});
                EXPECT_NEAR(b.value, a.value, 1e-12 * std::fabs(a.value));
                EXPECT_NEAR(b.derivative, a.derivative, 1e-12 * std::fabs(a.derivative));
                EXPECT_NEAR(b.explicitPart, a.explicitPart, 1e-12 * std::fabs(a.explicitPart));
                EXPECT_NEAR(b.implicitCoefficient, a.implicitCoefficient, 1e-12 * std::fabs(a.implicitCoefficient));
            }
        }
    }
}

TEST(NonLocalFluidity, WeakeningTermByHand)
{
    const RateWeakening w{0.08, 0.004};
    EXPECT_DOUBLE_EQ(rateWeakeningTerm(0.0, w), 0.08);
    EXPECT_NEAR(rateWeakeningTerm(0.004, w), 0.08 / std::exp(1.0), 1e-15);
    EXPECT_EQ(rateWeakeningTerm(std::numeric_limits<double>::infinity(), w), 0.0);
    EXPECT_EQ(rateWeakeningTerm(0.3, RateWeakening{0.0, 0.004}), 0.0);
    for (const Form& f : forms())
    {
        const Law l = law(f);
        EXPECT_DOUBLE_EQ(restingYieldRatio(l.constants, w), l.constants.etaS + 0.08);
        for (double p : {10.0, 1e3})
            for (double g : {1e-2, 0.3, 3.0})
            {
                const double mu = 0.45;
                // I = mu g d sqrt(rho_s / p), by hand.
                const double I = mu * g * 1e-3 * std::sqrt(2500.0 / p);
                const double off = fluidityStressRatio(g, mu, p, softGrains, l.constants, l.pointer());
                const double on = fluidityStressRatio(g, mu, p, softGrains, l.constants, l.pointer(), {}, w);
                EXPECT_NEAR(on - off, 0.08 * std::exp(-I / 0.004), 1e-14) << f.name << " p " << p << " g " << g;
                EXPECT_NEAR(fluiditySource(g, mu, p, softGrains, l.constants, l.pointer(), {}, w).value,
                            g * (mu - on), 1e-14 * g);
            }
        // At rest: etaG = mu_s + Delta, and the slope of s there is mu - mu_s - Delta at every pressure.
        for (double p : {0.0, 1.0, 1e3})
        {
            EXPECT_DOUBLE_EQ(fluidityStressRatio(0.0, 0.45, p, softGrains, l.constants, l.pointer(), {}, w),
                             l.constants.etaS + 0.08);
            EXPECT_NEAR(fluiditySource(0.0, 0.45, p, softGrains, l.constants, l.pointer(), {}, w).derivative,
                        0.45 - l.constants.etaS - 0.08, 1e-12);
        }
    }
}

TEST(NonLocalFluidity, WeakeningDerivativeAndBoundedLinearisation)
{
    const RateWeakening w{0.1, 0.003};
    for (const Form& f : forms())
    {
        const Law l = law(f);
        for (double p : {10.0, 1e3})
            for (double mu : {0.39, 0.42, 0.5})
                for (double g : {1e-3, 0.1, 1.0, 3.0, 30.0})
                {
                    const double h = 1e-6 * g;
                    const auto value = [&](double x)
                    { return fluiditySource(x, mu, p, softGrains, l.constants, l.pointer(), {}, w).value; };
                    const FluiditySource s = fluiditySource(g, mu, p, softGrains, l.constants, l.pointer(), {}, w);
                    const double eta = fluidityStressRatio(g, mu, p, softGrains, l.constants, l.pointer());
                    EXPECT_GE(s.explicitPart, 0.0);
                    EXPECT_LE(s.implicitCoefficient, 0.0);
                    EXPECT_NEAR(s.explicitPart + s.implicitCoefficient * g, s.value, 1e-13 * (mu * g));
                    if (std::fabs(eta - l.constants.etaS) < 1e-6) continue;  // the kink of max(eta, mu_s)
                    EXPECT_NEAR(s.derivative, (value(g + h) - value(g - h)) / (2.0 * h),
                                1e-6 * (std::fabs(s.derivative) + mu))
                        << f.name << " p " << p << " mu " << mu << " g " << g;
                }
    }
}

TEST(NonLocalFluidity, StartingHeightByHand)
{
    const ModelConstants c = tableII(0.5);  // etaS = 0.382
    const NonLocalConstants a{0.5};
    // mu = 0.5, Delta = 0.05: (pi/2) 0.5 mm / sqrt(0.5 - 0.432) = 0.7853982 / 0.2607681 mm = 3.011864 mm.
    EXPECT_NEAR(startingHeight(0.5, a, glass, c, RateWeakening{0.05, 0.01}), 0.5 * pi * 0.5e-3 / std::sqrt(0.068),
                1e-15);
    EXPECT_NEAR(0.5 * pi * 0.5e-3 / std::sqrt(0.068), 3.011864e-3, 1e-9);
    EXPECT_EQ(startingHeight(0.5, a, glass, c, RateWeakening{0.0, 0.01}), stoppingHeight(0.5, a, glass, c));
    EXPECT_TRUE(std::isinf(startingHeight(0.43, a, glass, c, RateWeakening{0.05, 0.01})));
    expectInvalid([&] { validate(RateWeakening{-0.01, 0.01}); }, "weakening");
    expectInvalid([&] { validate(RateWeakening{1.5, 0.01}); }, "weakening");
    expectInvalid([&] { validate(RateWeakening{0.1, 0.0}); }, "weakeningInertialNumber");
    expectInvalid([&] { validate(RateWeakening{0.1, 2.0}); }, "weakeningInertialNumber");
    expectInvalid([&] { fluiditySource(1.0, 0.4, 1e3, glass, c, nullptr, {}, RateWeakening{0.1, -1.0}); },
                  "weakeningInertialNumber");
}

// The optional flow-dependent amplitude (5): off, or A_rest = A, is the
// constant A^2 d^2; on, D is A_rest^2 d^2 at rest, A^2 d^2 in fast flow and
// where there is no pressure, the closed form in between with I_g worked by
// hand, dD/dg matches central differences; bad entries are named.
TEST(NonLocalFluidity, FlowDependentAmplitudeByHand)
{
    const NonLocalConstants a{0.3};
    const double d2 = 1e-6, A2 = 0.09, rest2 = 4.0;
    const FlowDependentAmplitude on{2.0, 1e-3, 0.0};
    for (double g : {0.0, 1.0, 100.0})
    {
        const FluidityDiffusion off =
            fluidityDiffusion(g, 0.45, 500.0, a, FlowDependentAmplitude{0.0, 1e-3, 0.0}, glass);
        EXPECT_DOUBLE_EQ(off.value, A2 * d2);
        EXPECT_EQ(off.derivative, 0.0);
        const FluidityDiffusion equal =
            fluidityDiffusion(g, 0.45, 500.0, a, FlowDependentAmplitude{0.3, 1e-3, 0.0}, glass);
        EXPECT_NEAR(equal.value, A2 * d2, 1e-20);
        EXPECT_NEAR(equal.derivative, 0.0, 1e-24);
    }
    EXPECT_NEAR(fluidityDiffusion(0.0, 0.45, 500.0, a, on, glass).value, rest2 * d2, 1e-18);
    EXPECT_NEAR(fluidityDiffusion(1e6, 0.45, 500.0, a, on, glass).value, A2 * d2, 1e-18);
    EXPECT_DOUBLE_EQ(fluidityDiffusion(1.0, 0.45, 0.0, a, on, glass).value, A2 * d2);  // no pressure: I_g = inf
    // g = 2 /s, mu = 0.45, p = 500 Pa: I_g = mu g d sqrt(rho_s / p) = 0.9e-3 sqrt(5) = 2.0125e-3.
    const double Ig = 0.45 * 2.0 * 1e-3 * std::sqrt(2500.0 / 500.0);
    EXPECT_NEAR(Ig, 2.01246e-3, 1e-8);
    const FluidityDiffusion D = fluidityDiffusion(2.0, 0.45, 500.0, a, on, glass);
    EXPECT_NEAR(D.value, d2 * (A2 + (rest2 - A2) * std::exp(-Ig / 1e-3)), 1e-18);
    const double h = 1e-6;
    const double central = (fluidityDiffusion(2.0 + h, 0.45, 500.0, a, on, glass).value
                            - fluidityDiffusion(2.0 - h, 0.45, 500.0, a, on, glass).value) / (2.0 * h);
    EXPECT_NEAR(D.derivative, central, 1e-6 * std::fabs(central));
    EXPECT_LT(D.derivative, 0.0);
    EXPECT_EQ(restingAmplitude(a, on), 2.0);
    EXPECT_EQ(restingAmplitude(a, FlowDependentAmplitude{0.0, 1.0, 0.0}), 0.3);
    expectInvalid([&] { validate(FlowDependentAmplitude{0.2, 1e-3, 0.0}, a); }, "restingAmplitude");  // below A
    expectInvalid([&] { validate(FlowDependentAmplitude{11.0, 1e-3, 0.0}, a); }, "restingAmplitude");
    expectInvalid([&] { validate(FlowDependentAmplitude{2.0, 0.0, 0.0}, a); }, "amplitudeInertialNumber");
    expectInvalid([&] { validate(FlowDependentAmplitude{2.0, 1.5, 0.0}, a); }, "amplitudeInertialNumber");
    expectInvalid([&] { validate(FlowDependentAmplitude{0.0, 0.0, 0.0}, a); }, "amplitudeInertialNumber");  // off too
    expectInvalid([&] { validate(FlowDependentAmplitude{-1.0, 1e-3, 0.0}, a); }, "restingAmplitude");
    expectInvalid([&] { fluidityDiffusion(std::nan(""), 0.45, 500.0, a, on, glass); }, "fluidity");
    // FOAM_SIGFPE: no invalid operation or overflow where p_mean / rho_s underflows (I_g infinite for any g > 0;
    // an interFoam case's air held such pressures), down to the smallest denormal pressure, for stress ratios
    // up to 2 (the model bounds mu by the law's largest) and fluidities up to 1e6 /s.
    expectFiniteDiffusion(a, on, {1e-300, 1e-320, 4.9e-324}, A2 * d2, rest2 * d2);
}

// The face diffusivity of a flow-dependent amplitude: the mean of D(g) over [g1, g2], against Simpson's
// rule on D itself (both variants, spans from 1e-9 to 1e6 /s, from g = 0 and above it); symmetric in g1, g2;
// D(g) where g1 = g2; A_rest^2 d^2 by stress at p = 0; A^2 d^2 with the dependence off; the wall case (g1 = 0)
// far below the mean of the two ends' D (what a face took before); finite with no FP exception at extremes.
TEST(NonLocalFluidity, FluidityDiffusionSecantIsTheMeanOverTheFluidities)
{
    const NonLocalConstants a{0.3};
    const double d2 = 1e-6, A2 = 0.09, rest2 = 4.0;
    for (const FlowDependentAmplitude on : {FlowDependentAmplitude{2.0, 1e-3, 0.0},
                                            FlowDependentAmplitude{2.0, 1e-3, 24.525}})
        for (double p : {1.0, 500.0})
            for (double g1 : {0.0, 0.3})
                for (double span : {1e-9, 1e-2, 1.0, 30.0, 1e6})
                {
                    const double g2 = g1 + span;
                    // Simpson in t, g = g1 + span t^4 (dg = 4 span t^3 dt): the nodes crowd at g1, where
                    // exp(-k g) decays over 1/k (down to 0.04 /s here) also when the span is 1e6 /s
                    const int n = 200000;
                    double sum = 0;
                    for (int i = 0; i <= n; ++i)
                    {
                        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
                        const double t = double(i) / n;
                        sum += w * 4.0 * t * t * t
                               * fluidityDiffusion(g1 + span * t * t * t * t, 0.45, p, a, on, glass).value;
                    }
                    const double simpson = sum / (3.0 * n);
                    const double secant = fluidityDiffusionSecant(g1, g2, 0.45, p, a, on, glass);
                    EXPECT_NEAR(secant, simpson, 1e-6 * simpson) << on.stress << " " << p << " " << g1 << " " << span;
                    EXPECT_DOUBLE_EQ(fluidityDiffusionSecant(g2, g1, 0.45, p, a, on, glass), secant);
                }
    const FlowDependentAmplitude byStress{2.0, 1e-3, 24.525};
    EXPECT_DOUBLE_EQ(fluidityDiffusionSecant(2.0, 2.0, 0.45, 500.0, a, byStress, glass),
                     fluidityDiffusion(2.0, 0.45, 500.0, a, byStress, glass).value);
    EXPECT_DOUBLE_EQ(fluidityDiffusionSecant(0.0, 50.0, 0.45, 0.0, a, byStress, glass), rest2 * d2);
    EXPECT_DOUBLE_EQ(fluidityDiffusionSecant(0.0, 50.0, 0.45, 500.0, a, FlowDependentAmplitude{0.0, 1e-3, 0.0}, glass),
                     A2 * d2);
    // A wall at g = 0 beside a cell at 2000 /s (x = k g = 41 by stress at 500 Pa): the mean over the
    // fluidities, A^2 d^2 + (A_rest^2 - A^2) d^2 (1 - exp(-x)) / x, is far below the ends' mean, ~A_rest^2 d^2 / 2.
    const double ends = 0.5 * (fluidityDiffusion(0.0, 0.45, 500.0, a, byStress, glass).value
                               + fluidityDiffusion(2000.0, 0.45, 500.0, a, byStress, glass).value);
    EXPECT_LT(fluidityDiffusionSecant(0.0, 2000.0, 0.45, 500.0, a, byStress, glass), 0.1 * ends);
    for (const FlowDependentAmplitude on : {FlowDependentAmplitude{2.0, 1e-3, 0.0}, byStress})
        for (double p : {0.0, 4.9e-324, 1e-300, 1.0, 1e300, std::numeric_limits<double>::max()})
            for (double g1 : {0.0, 1e-300, 1.0, 1e6, HUGE_VAL})
                for (double g2 : {0.0, 1.0, 1e300, HUGE_VAL})
                    for (double mu : {0.0, 0.45, 2.0})
                    {
                        std::feclearexcept(FE_ALL_EXCEPT);
                        const double D = fluidityDiffusionSecant(g1, g2, mu, p, a, on, glass);
                        EXPECT_EQ(std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW), 0)
                            << p << " " << g1 << " " << g2 << " " << mu;
                        EXPECT_GE(D, A2 * d2 * (1 - 1e-12));
                        EXPECT_LE(D, rest2 * d2 * (1 + 1e-12));
                    }
    expectInvalid([&] { fluidityDiffusionSecant(std::nan(""), 1.0, 0.45, 500.0, a, byStress, glass); }, "fluidity");
}

// The variant by stress: x = I_g p_mean / sigma_A = mu g d sqrt(rho_s p_mean)
// / sigma_A in place of I_g / I_A. Worked by hand at one point; I_A plays no
// part; D = A_rest^2 d^2 at a free surface (p = 0) for any g; at one I_g a
// deeper point (larger p) carries the shorter length; dD/dg matches central
// differences; finite with no floating-point exception down to denormal
// pressures and up to huge ones; bad sigma_A is named.
TEST(NonLocalFluidity, FlowDependentAmplitudeByStress)
{
    const NonLocalConstants a{0.3};
    const double d2 = 1e-6, A2 = 0.09, rest2 = 4.0;
    const FlowDependentAmplitude on{2.0, 1e-3, 24.525};  // sigma_A = rho_s g d at g = 9.81 m/s^2
    // g = 2 /s, mu = 0.45, p = 500 Pa: x = 0.45 * 2 * 1e-3 * sqrt(2500 * 500) / 24.525 = 1.006231 / 24.525
    const double x = 0.45 * 2.0 * 1e-3 * std::sqrt(2500.0 * 500.0) / 24.525;
    EXPECT_NEAR(x, 4.102877e-2, 1e-8);
    const FluidityDiffusion D = fluidityDiffusion(2.0, 0.45, 500.0, a, on, glass);
    EXPECT_NEAR(D.value, d2 * (A2 + (rest2 - A2) * std::exp(-x)), 1e-18);
    EXPECT_DOUBLE_EQ(fluidityDiffusion(2.0, 0.45, 500.0, a, FlowDependentAmplitude{2.0, 0.5, 24.525}, glass).value,
                     D.value);  // I_A unused
    for (double g : {0.0, 1.0, 1e6}) EXPECT_DOUBLE_EQ(fluidityDiffusion(g, 0.45, 0.0, a, on, glass).value, rest2 * d2);
    // The same I_g (g scaled by sqrt(p)) at a deeper point: a shorter length; by I_A the two are equal.
    const FlowDependentAmplitude byI{2.0, 1e-3, 0.0};
    const double g1 = 20.0, g4 = g1 * 2.0;  // p 100 and 400 Pa: I_g equal
    EXPECT_NEAR(fluidityDiffusion(g1, 0.45, 100.0, a, byI, glass).value,
                fluidityDiffusion(g4, 0.45, 400.0, a, byI, glass).value, 1e-18);
    EXPECT_GT(fluidityDiffusion(g1, 0.45, 100.0, a, on, glass).value,
              fluidityDiffusion(g4, 0.45, 400.0, a, on, glass).value);
    const double h = 1e-6;
    const double central = (fluidityDiffusion(2.0 + h, 0.45, 500.0, a, on, glass).value
                            - fluidityDiffusion(2.0 - h, 0.45, 500.0, a, on, glass).value) / (2.0 * h);
    EXPECT_NEAR(D.derivative, central, 1e-6 * std::fabs(central));
    EXPECT_LT(D.derivative, 0.0);
    expectFiniteDiffusion(a, on, {0.0, 4.9e-324, 1e-300, 1.0, 1e300, std::numeric_limits<double>::max()}, A2 * d2,
                          rest2 * d2);
    expectInvalid([&] { validate(FlowDependentAmplitude{2.0, 1e-3, -1.0}, a); }, "amplitudeStress");
    expectInvalid([&] { validate(FlowDependentAmplitude{2.0, 1e-3, std::nan("")}, a); }, "amplitudeStress");
    expectInvalid([&] { validate(FlowDependentAmplitude{2.0, 1e-3, HUGE_VAL}, a); }, "amplitudeStress");
}
