// The non-local inclined layer against hand-worked limits: A = 0 is the
// local profile of layerFlow::chute, the profile converges to it as A -> 0
// and as h -> infinity (a base boundary layer of fixed thickness), and the
// layer stops below the closed-form h_stop (steady and time-dependent).
#include "nonLocalChute.hpp"

#include "invalidParameter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace granular;
using namespace granular::layerFlow;

namespace
{
constexpr double pi = 3.14159265358979323846;
const Material beads{1e-3, 2500.0, 7e7};
constexpr double rho = 1500.0, gravity = 9.81;

NonLocalChute layer(double height, double angleDegrees, double amplitude)
{
    NonLocalChute c{height, angleDegrees * pi / 180.0, gravity, rho};
    c.nonLocal.amplitude = amplitude;
    return c;
}

double surfaceVelocity(const NonLocalProfile& p)
{
    return p.profile.velocity.back();
}

double localSurfaceVelocity(const NonLocalChute& c, int points, const ModelConstants& k, const WellPosedForm* w)
{
    return chute({c.height, c.angle, c.gravity, c.bulkDensity}, points, beads, k, w).velocity.back();
}
}  // namespace

// A = 0: the local law, node for node (the same trapezoidal rule on the same nodes).
TEST(NonLocalChute, ZeroAmplitudeIsTheLocalProfile)
{
    const ModelConstants c = tableII(0.5);
    const WellPosedForm form = wellPosedForm(c);
    for (const WellPosedForm* w : {static_cast<const WellPosedForm*>(nullptr), &form})
    {
        const NonLocalChute nl = layer(0.01, 25.0, 0.0);
        const NonLocalProfile p = nonLocalChute(nl, 801, beads, c, w);
        const Profile local = chute({nl.height, nl.angle, gravity, rho}, 801, beads, c, w);
        for (std::size_t i = 0; i < local.z.size(); ++i)
            EXPECT_NEAR(p.profile.velocity[i], local.velocity[i], 1e-10 * local.velocity.back()) << i;
    }
}

// A -> 0 with the base boundary layer resolved: the surface velocity
// converges to the local one like A (the deficit is gammaDot_loc(0) times a
// length proportional to A d, at fixed resolution of that length).
TEST(NonLocalChute, SmallAmplitudeConvergesToTheLocalProfileLikeA)
{
    const ModelConstants c = tableII(0.5);
    const double height = 0.01;
    const double local = localSurfaceVelocity(layer(height, 25.0, 0.0), 20001, c, nullptr);
    std::vector<double> deficit;
    for (double amplitude : {1e-1, 1e-2})
    {
        const NonLocalProfile p = nonLocalChute(layer(height, 25.0, amplitude), 20001, beads, c);
        ASSERT_TRUE(p.flowing);
        deficit.push_back((local - surfaceVelocity(p)) / local);
    }
    EXPECT_GT(deficit[0], 0.0);
    EXPECT_GT(deficit[1], 0.0);
    EXPECT_NEAR(deficit[0] / deficit[1], 10.0, 1.5);  // linear in A
    // Size by hand: g relaxes to g_loc over xi = A d / sqrt(I eta'(I)) (the
    // linearisation of s about g_loc); at mu = tan 25 = 0.4663 the hard law's
    // saturation s = (mu - etaS)/alpha1 = 0.228, I eta' = alpha1 beta1 s (1 - s)
    // = 0.0977, so xi = 0.032 d at A = 0.01; the deficit gammaDot_loc(0) xi
    // over u_s = (2/3) gammaDot_loc(0) h (Bagnold) is 1.5 xi/h = 4.8e-3 at
    // h = 10 d, times an O(1) factor of the nonlinear front (1.27 for a
    // quadratic source): within a factor 2.
    EXPECT_GT(deficit[1], 0.5 * 4.8e-3);
    EXPECT_LT(deficit[1], 2.0 * 4.8e-3);
}

// Thick layers: the boundary layer has a fixed thickness, so the relative
// deficit falls like 1/h (deficit x h the same at 100, 200 and 400 d to 10 %).
TEST(NonLocalChute, ThickLayersApproachTheLocalProfileLikeOneOverH)
{
    const ModelConstants c = tableII(0.5);
    std::vector<double> scaled;
    for (double heightInD : {100.0, 200.0, 400.0})
    {
        const NonLocalChute nl = layer(heightInD * beads.diameter, 25.0, 0.5);
        const int points = static_cast<int>(40 * heightInD) + 1;  // dz = d/40 resolves xi ~ 1.5 d
        const double local = localSurfaceVelocity(nl, points, c, nullptr);
        const double deficit = (local - surfaceVelocity(nonLocalChute(nl, points, beads, c))) / local;
        EXPECT_GT(deficit, 0.0);
        scaled.push_back(deficit * heightInD);
    }
    EXPECT_NEAR(scaled[1] / scaled[0], 1.0, 0.1);
    EXPECT_NEAR(scaled[2] / scaled[1], 1.0, 0.1);
    EXPECT_LT(scaled[2] / 400.0, 0.02);
}

// The closed form by hand: theta = 25 deg, r = 1: mu = tan 25 = 0.466308,
// mu - mu_s = 0.084308, sqrt = 0.290358; A = 0.5, d = 1 mm:
// h_stop = pi 0.5e-3 / 2 / 0.290358 = 2.70494e-3 m.
TEST(NonLocalChute, StoppingHeightOfTheLayerByHand)
{
    const ModelConstants c = tableII(0.5);
    EXPECT_NEAR(chuteStoppingHeight(layer(0.01, 25.0, 0.5), beads, c), 2.70494e-3, 2e-8);
    EXPECT_NEAR(chuteStoppingAngle(layer(2.70494e-3, 0.0, 0.5), beads, c) * 180.0 / pi, 25.0, 1e-4);
    NonLocalChute sigmaZZ = layer(0.01, 25.0, 0.5);
    sigmaZZ.continuumPressure.normalStressRatio = 1.05;  // mu = 1.05 tan 25 = 0.489623
    EXPECT_NEAR(chuteStoppingHeight(sigmaZZ, beads, c), pi * 0.5e-3 / 2.0 / std::sqrt(0.489623 - 0.382), 1e-8);
}

// Steady states across h_stop: only g = 0 below, a flowing layer above; the
// threshold found by bisection on the 1-D solver is the closed form.
TEST(NonLocalChute, SteadyLayerStopsBelowTheStoppingHeight)
{
    for (bool soft : {false, true})
    {
        ModelConstants c = tableII(0.5);
        if (!soft) c.alpha2 = 0.0;
        const WellPosedForm form = wellPosedForm(c);
        for (const WellPosedForm* w : {static_cast<const WellPosedForm*>(nullptr), &form})
        {
            const double hStop = chuteStoppingHeight(layer(1.0, 23.0, 0.6), beads, c);
            EXPECT_FALSE(nonLocalChute(layer(0.97 * hStop, 23.0, 0.6), 401, beads, c, w).flowing);
            const NonLocalProfile above = nonLocalChute(layer(1.03 * hStop, 23.0, 0.6), 401, beads, c, w);
            EXPECT_TRUE(above.flowing);
            EXPECT_GT(surfaceVelocity(above), 0.0);
            double lo = 0.8 * hStop, hi = 1.2 * hStop;
            for (int i = 0; i < 20; ++i)
            {
                const double h = 0.5 * (lo + hi);
                (nonLocalChute(layer(h, 23.0, 0.6), 401, beads, c, w).flowing ? hi : lo) = h;
            }
            EXPECT_NEAR(0.5 * (lo + hi), hStop, 2e-3 * hStop) << (soft ? "soft" : "hard") << (w ? " wellPosed" : "");
        }
    }
}

// Time-dependent: a small perturbation of the rest state decays below h_stop
// and grows above it, towards the steady flowing layer; g >= 0 throughout.
TEST(NonLocalChute, PerturbationDecaysBelowAndGrowsAboveTheStoppingHeight)
{
    const ModelConstants c = tableII(0.5);
    const double hStop = chuteStoppingHeight(layer(1.0, 24.0, 0.5), beads, c);
    const int points = 201;
    for (double ratio : {0.9, 1.1})
    {
        const NonLocalChute nl = layer(ratio * hStop, 24.0, 0.5);
        std::vector<double> start(points);
        for (int i = 0; i < points; ++i) start[i] = 1e-3 * std::sin(0.5 * pi * i / (points - 1));
        // t0 = 1 s; growth rate (mu - mu_s)(1 - 1/ratio^2)/t0 = 0.011 1/s above: 3000 s is 33 e-foldings.
        const FluidityEvolution e = evolveNonLocalChute(nl, start, 1.0, 3000.0, 3000, beads, c);
        for (double g : e.final.fluidity) EXPECT_GE(g, 0.0);
        if (ratio < 1.0)
            EXPECT_LT(e.maximumFluidity.back(), 1e-2 * e.maximumFluidity.front());
        else
        {
            EXPECT_GT(e.maximumFluidity.back(), 1e2 * e.maximumFluidity.front());
            const NonLocalProfile steady = nonLocalChute(nl, points, beads, c);
            EXPECT_NEAR(e.surfaceVelocity.back(), surfaceVelocity(steady), 1e-3 * surfaceVelocity(steady));
        }
    }
}

// A zero-gradient base has no sink of fluidity: no stopping height.
TEST(NonLocalChute, ZeroGradientBaseNeverStops)
{
    const ModelConstants c = tableII(0.5);
    NonLocalChute nl = layer(0.3 * chuteStoppingHeight(layer(1.0, 23.0, 0.6), beads, c), 23.0, 0.6);
    EXPECT_FALSE(nonLocalChute(nl, 201, beads, c).flowing);
    nl.base = BaseFluidity::zeroGradient;
    EXPECT_TRUE(nonLocalChute(nl, 201, beads, c).flowing);
}

NonLocalChute robin(double height, double angleDegrees, double amplitude, double baseLength)
{
    NonLocalChute c = layer(height, angleDegrees, amplitude);
    c.base = BaseFluidity::robin;
    c.baseLength = baseLength;
    return c;
}

// The Robin base g = l_b dg/dz between its limits: l_b -> 0 is the g = 0
// base node for node, l_b -> inf the zero-gradient base; in between the
// surface velocity lies between the two and grows with l_b.
TEST(NonLocalChute, RobinBaseBetweenItsLimits)
{
    const ModelConstants c = tableII(0.5);
    const int points = 401;
    const NonLocalChute base = layer(0.008, 25.0, 0.6);
    NonLocalChute gradient = base;
    gradient.base = BaseFluidity::zeroGradient;
    const NonLocalProfile zero = nonLocalChute(base, points, beads, c);
    const NonLocalProfile free = nonLocalChute(gradient, points, beads, c);
    ASSERT_TRUE(zero.flowing);
    const NonLocalProfile small = nonLocalChute(robin(0.008, 25.0, 0.6, 1e-9), points, beads, c);
    const NonLocalProfile large = nonLocalChute(robin(0.008, 25.0, 0.6, 1e12), points, beads, c);
    for (int i = 0; i < points; ++i)
    {
        EXPECT_NEAR(small.fluidity[i], zero.fluidity[i], 1e-7 * zero.fluidity.back()) << i;
        EXPECT_NEAR(large.fluidity[i], free.fluidity[i], 1e-7 * free.fluidity.back()) << i;
    }
    EXPECT_NEAR(surfaceVelocity(small), surfaceVelocity(zero), 1e-7 * surfaceVelocity(zero));
    EXPECT_NEAR(surfaceVelocity(large), surfaceVelocity(free), 1e-7 * surfaceVelocity(free));
    double previous = surfaceVelocity(zero);
    for (double lb : {0.1, 0.5, 2.0, 10.0})
    {
        const double u = surfaceVelocity(nonLocalChute(robin(0.008, 25.0, 0.6, lb), points, beads, c));
        EXPECT_GT(u, previous) << lb;
        previous = u;
    }
    EXPECT_LT(previous, surfaceVelocity(free));
    // The discrete Robin condition itself: g_0 = l_b (g_1 - g_-1)/(2 dz) holds by construction; its
    // one-sided form g_0 = l_b (-3 g_0 + 4 g_1 - g_2)/(2 dz) to second order at l_b = 1 d.
    const NonLocalProfile one = nonLocalChute(robin(0.008, 25.0, 0.6, 1.0), points, beads, c);
    const double dz = 0.008 / (points - 1), lb = beads.diameter;
    const double slope = (-3.0 * one.fluidity[0] + 4.0 * one.fluidity[1] - one.fluidity[2]) / (2.0 * dz);
    EXPECT_GT(one.fluidity[0], 0.0);
    EXPECT_NEAR(one.fluidity[0], lb * slope, 1e-2 * one.fluidity[0]);
}

// The threshold of the Robin base by bisection on the 1-D solver against
// the closed form by hand: theta = 23 deg, mu = tan 23 = 0.424475, mu - mu_s
// = 0.042475 (etaS = 0.382), A = 0.6, d = 1 mm: xi = 0.6e-3 / 0.206095 =
// 2.911290e-3 m; l_b = 1.5 d: h_stop = xi atan(xi / l_b) = 3.187964e-3 m
// (g = 0 base: 4.57306e-3). Steady and time-dependent.
TEST(NonLocalChute, RobinBaseStopsBelowItsStoppingHeight)
{
    const ModelConstants c = tableII(0.5);
    const double expected = 3.187964e-3;
    EXPECT_NEAR(chuteStoppingHeight(robin(1.0, 23.0, 0.6, 1.5), beads, c), expected, 1e-8);
    EXPECT_NEAR(chuteStoppingAngle(robin(expected, 0.0, 0.6, 1.5), beads, c) * 180.0 / pi, 23.0, 1e-4);
    EXPECT_FALSE(nonLocalChute(robin(0.97 * expected, 23.0, 0.6, 1.5), 801, beads, c).flowing);
    EXPECT_TRUE(nonLocalChute(robin(1.03 * expected, 23.0, 0.6, 1.5), 801, beads, c).flowing);
    double lo = 0.8 * expected, hi = 1.2 * expected;
    for (int i = 0; i < 20; ++i)
    {
        const double h = 0.5 * (lo + hi);
        (nonLocalChute(robin(h, 23.0, 0.6, 1.5), 801, beads, c).flowing ? hi : lo) = h;
    }
    EXPECT_NEAR(0.5 * (lo + hi), expected, 2e-3 * expected);
    const int points = 201;
    for (double ratio : {0.9, 1.1})
    {
        std::vector<double> start(points, 1e-3);
        const FluidityEvolution e =
            evolveNonLocalChute(robin(ratio * expected, 23.0, 0.6, 1.5), start, 1.0, 3000.0, 3000, beads, c);
        for (double g : e.final.fluidity) EXPECT_GE(g, 0.0);
        if (ratio < 1.0)
            EXPECT_LT(e.maximumFluidity.back(), 1e-2 * e.maximumFluidity.front());
        else
            EXPECT_GT(e.maximumFluidity.back(), 1e2 * e.maximumFluidity.front());
    }
}

// g >= 0 from any non-negative start, at any angle, for each form.
TEST(NonLocalChute, FluidityStaysNonNegative)
{
    const ModelConstants c = tableII(0.5);
    const WellPosedForm form = wellPosedForm(c);
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (double angle : {15.0, 22.0, 30.0})
        for (const WellPosedForm* w : {static_cast<const WellPosedForm*>(nullptr), &form})
        {
            std::vector<double> start(101);
            for (double& g : start) g = std::pow(10.0, 6.0 * unit(random) - 3.0);
            const FluidityEvolution e = evolveNonLocalChute(layer(0.005, angle, 0.5), start, 1e-3, 1.0, 100, beads, c, w);
            for (double g : e.final.fluidity) EXPECT_GE(g, 0.0);
            for (double u : e.surfaceVelocity) EXPECT_TRUE(std::isfinite(u));
        }
}

TEST(NonLocalChute, BadSettingsNameTheEntry)
{
    const ModelConstants c = tableII(0.5);
    const auto named = [&](NonLocalChute nl, int points, const std::string& name)
    {
        try
        {
            nonLocalChute(nl, points, beads, c);
            ADD_FAILURE() << "accepted";
        }
        catch (const InvalidParameter& e)
        {
            EXPECT_EQ(e.name(), name);
        }
    };
    named(layer(-1.0, 25.0, 0.5), 101, "height");
    named(layer(0.01, 25.0, -0.5), 101, "amplitude");
    named(layer(0.01, 95.0, 0.5), 101, "angle");
    named(layer(0.01, 25.0, 0.5), 3, "points");
    named(robin(0.01, 25.0, 0.5, 0.0), 101, "base length");
    named(robin(0.01, 25.0, 0.5, -1.0), 101, "base length");
    named(robin(0.01, 25.0, 0.5, std::nan("")), 101, "base length");
    EXPECT_THROW(nonLocalChute(layer(0.01, 40.0, 0.5), 101, beads, c), std::domain_error);  // tan 40 > etaS + alpha1
}

// The rate weakening ((4) of nonLocalFluidity.hpp) in the layer.
namespace
{
NonLocalChute weakened(double height, double angleDegrees, double amplitude, double excess, double Iw)
{
    NonLocalChute c = layer(height, angleDegrees, amplitude);
    c.weakening = {excess, Iw};
    return c;
}

// A bistable layer's saddle-node h_stop against the dynamics (implicit Euler,
// t0 = 1 s, `duration` in `steps`; independent of the steady solver and its
// bisection): started from the local profile, 3 % below h_stop it comes to
// rest, 3 % above it flows on at the steady solve's speed.
void expectSaddleNodeOfTheDynamics(const NonLocalChute& base, double hStop, const ModelConstants& c, int points,
                                   double duration, int steps)
{
    for (double ratio : {0.97, 1.03})
    {
        NonLocalChute nl = base;
        nl.height = ratio * hStop;
        const NonLocalProfile local = nonLocalChute(layer(nl.height, base.angle * 180.0 / pi, 0.0), points, beads, c);
        const FluidityEvolution e = evolveNonLocalChute(nl, local.fluidity, 1.0, duration, steps, beads, c);
        if (ratio < 1.0)
            EXPECT_LT(e.maximumFluidity.back(), 1e-3 * e.maximumFluidity.front()) << ratio;
        else
        {
            const NonLocalProfile steady = nonLocalChute(nl, points, beads, c);
            ASSERT_TRUE(steady.flowing && steady.stable);
            EXPECT_NEAR(e.surfaceVelocity.back(), surfaceVelocity(steady), 1e-3 * surfaceVelocity(steady));
        }
    }
}

// Hysteresis: between h_stop and h_start (their geometric mean) a small
// perturbation of rest decays while the flowing state persists.
void expectHysteresis(const NonLocalChute& base, double hStop, double hStart, const ModelConstants& c, int points)
{
    NonLocalChute between = base;
    between.height = std::sqrt(hStop * hStart);
    std::vector<double> start(points);
    for (int i = 0; i < points; ++i) start[i] = 1e-3 * std::sin(0.5 * pi * i / (points - 1));
    const FluidityEvolution rest = evolveNonLocalChute(between, start, 1.0, 3000.0, 3000, beads, c);
    EXPECT_LT(rest.maximumFluidity.back(), 1e-2 * rest.maximumFluidity.front());
    EXPECT_TRUE(nonLocalChute(between, points, beads, c).flowing);
}
}  // namespace

// Off, the bisection of the steady solver finds the closed form's h_stop (the
// bisection's code path against the closed form).
TEST(NonLocalChute, BisectedStoppingHeightWithoutWeakeningIsTheClosedForm)
{
    const ModelConstants c = tableII(0.5);
    for (double angle : {23.0, 26.0})
    {
        const double closed = chuteStoppingHeight(layer(1.0, angle, 0.6), beads, c);
        const double bisected =
            nonLocalChuteStoppingHeight(layer(1.0, angle, 0.6), 401, beads, c, nullptr, 0.3 * closed, 3.0 * closed, 1e-4);
        // 3e-3: within 0.22 % below the continuous threshold the decay to rest is so slow that the steady
        // solve's residual criterion is met before g falls below its 1e-9 g_loc cut (as in
        // SteadyLayerStopsBelowTheStoppingHeight, which allows 2e-3); independent of the grid (401, 1601).
        EXPECT_NEAR(bisected, closed, 3e-3 * closed) << angle;
    }
}

// On: the saddle-node h_stop of the steady branch against the dynamics
// (implicit Euler, independent of the steady solver and its bisection): a
// flowing layer (started from the local profile) 3 % below h_stop comes to
// rest, 3 % above it keeps flowing. Hysteresis: h_start > h_stop, and between
// them a small perturbation of the rest state decays while the flowing state
// persists. Abrupt: just above h_stop the layer flows at a finite fraction of
// its speed at 1.5 h_stop; without the weakening that fraction vanishes with
// (h - h_stop).
TEST(NonLocalChute, WeakeningGivesASaddleNodeAndHysteresis)
{
    const ModelConstants c = tableII(0.5);  // etaS = 0.382; 24 deg: mu = 0.4452 < mu_s + Delta = 0.482
    const int points = 201;
    const NonLocalChute base = weakened(1.0, 24.0, 0.5, 0.1, 0.003);
    const double hStop = nonLocalChuteStoppingHeight(base, points, beads, c, nullptr, 0.5e-3, 0.1, 1e-4);
    ASSERT_TRUE(std::isfinite(hStop));
    EXPECT_TRUE(std::isinf(chuteStartingHeight(base, beads, c)));  // mu < mu_s + Delta: never starts
    const double hStopOff = chuteStoppingHeight(layer(1.0, 24.0, 0.5), beads, c);
    EXPECT_GT(hStop, hStopOff);  // etaG >= eta: the weakening only removes flowing states
    // The slowest rate near the saddle-node is small: 2e5 s, steps of 20 s.
    expectSaddleNodeOfTheDynamics(base, hStop, c, points, 2e5, 10000);
    // Hysteresis at 26 deg (mu = 0.4877, mu_s + Delta = 0.482 < mu: h_start finite) between h_stop and h_start.
    const NonLocalChute steep = weakened(1.0, 26.0, 0.5, 0.1, 0.003);
    const double hStart = chuteStartingHeight(steep, beads, c);
    EXPECT_NEAR(hStart, 0.5 * pi * 0.5e-3 / std::sqrt(0.5 * std::tan(26.0 * pi / 180.0) * 0 + std::tan(26.0 * pi / 180.0) - 0.482),
                1e-12);
    const double hStopSteep = nonLocalChuteStoppingHeight(steep, points, beads, c, nullptr, 0.5e-3, 0.1, 1e-4);
    ASSERT_LT(hStopSteep, 0.8 * hStart);
    expectHysteresis(steep, hStopSteep, hStart, c, points);
    // Abrupt: u_s at 1.002 h_stop over u_s at 1.02 h_stop. A saddle-node has u_s = u* + O(sqrt(h - h_stop)),
    // u* > 0: the ratio is near 1; the continuous branch without weakening has u_s ~ (h - h_stop): 0.1.
    const auto us = [&](NonLocalChute nl, double h)
    {
        nl.height = h;
        return surfaceVelocity(nonLocalChute(nl, points, beads, c));
    };
    const double ratioOn = us(base, 1.002 * hStop) / us(base, 1.02 * hStop);
    const double ratioOff = us(layer(1.0, 24.0, 0.5), 1.002 * hStopOff) / us(layer(1.0, 24.0, 0.5), 1.02 * hStopOff);
    EXPECT_GT(ratioOn, 0.6) << ratioOn;
    EXPECT_LT(ratioOff, 0.3) << ratioOff;
}

// The flow-dependent amplitude ((5) of nonLocalFluidity.hpp) in the layer.
namespace
{
NonLocalChute dependent(double height, double angleDegrees, double amplitude, double resting, double IA)
{
    NonLocalChute c = layer(height, angleDegrees, amplitude);
    c.amplitudeDependence = {resting, IA, 0.0};
    return c;
}
}  // namespace

// A_rest = A (on, through the divergence-form code path with its slope
// terms) is the constant-A layer, node for node.
TEST(NonLocalChute, FlowDependentAmplitudeEqualToAIsTheConstantLayer)
{
    const ModelConstants c = tableII(0.5);
    for (double angle : {23.0, 26.0})
    {
        const NonLocalProfile constant = nonLocalChute(layer(0.01, angle, 0.6), 401, beads, c);
        const NonLocalProfile equal = nonLocalChute(dependent(0.01, angle, 0.6, 0.6, 1e-3), 401, beads, c);
        ASSERT_TRUE(constant.flowing);
        for (std::size_t i = 0; i < constant.fluidity.size(); ++i)
            EXPECT_NEAR(equal.fluidity[i], constant.fluidity[i], 1e-9 * constant.fluidity.back()) << i;
    }
}

// On: the branch's saddle-node h_stop lies between the linear thresholds at
// A (the flowing bulk's) and at A_rest (h_start), and the dynamics (implicit
// Euler with the coefficient lagged, independent of the steady solver and
// its bisection) agree: a flowing layer 3 % below h_stop comes to rest, 3 %
// above it keeps flowing at the steady solve's speed; between h_stop and
// h_start a small perturbation of rest decays while the flowing state
// persists; just above h_stop the layer flows at a finite fraction of its
// speed 2 % higher (a saddle-node, not a continuous branch).
TEST(NonLocalChute, FlowDependentAmplitudeGivesASaddleNodeAndHysteresis)
{
    const ModelConstants c = tableII(0.5);
    const int points = 201;
    const NonLocalChute base = dependent(1.0, 24.0, 0.25, 3.0, 1e-3);
    const double hStop = nonLocalChuteStoppingHeight(base, points, beads, c, nullptr, 0.5e-3, 0.1, 1e-4);
    const double hStart = chuteStartingHeight(base, beads, c);
    const double mu = std::tan(24.0 * pi / 180.0);
    EXPECT_NEAR(hStart, 0.5 * pi * 3.0e-3 / std::sqrt(mu - c.etaS), 1e-12);
    EXPECT_GT(hStop, chuteStoppingHeight(layer(1.0, 24.0, 0.25), beads, c));
    ASSERT_LT(hStop, 0.8 * hStart);
    expectSaddleNodeOfTheDynamics(base, hStop, c, points, 2e4, 10000);
    expectHysteresis(base, hStop, hStart, c, points);
    const auto us = [&](double h)
    {
        NonLocalChute nl = base;
        nl.height = h;
        return surfaceVelocity(nonLocalChute(nl, points, beads, c));
    };
    EXPECT_GT(us(1.002 * hStop) / us(1.02 * hStop), 0.6);
}

// By stress (x = I_g p / sigma_A): the same saddle-node between the linear
// thresholds at A and A_rest, confirmed by the dynamics (implicit Euler,
// independent of the steady solver's bisection), and what the variant is
// for: a layer far above its h_stop flows as the constant short-length layer
// (its bulk carries A), one just above h_stop at a fraction of it.
TEST(NonLocalChute, FlowDependentAmplitudeByStress)
{
    const ModelConstants c = tableII(0.5);
    const int points = 201;
    NonLocalChute base = dependent(1.0, 24.0, 0.25, 3.0, 1e-3);
    base.amplitudeDependence.stress = 3e-3 * 2500.0 * gravity * 1e-3;  // 3e-3 rho_s g d
    const double hStop = nonLocalChuteStoppingHeight(base, points, beads, c, nullptr, 0.5e-3, 0.1, 1e-4);
    const double hStart = chuteStartingHeight(base, beads, c);
    EXPECT_GT(hStop, 2.0 * chuteStoppingHeight(layer(1.0, 24.0, 0.25), beads, c));
    ASSERT_LT(hStop, 0.8 * hStart);
    expectSaddleNodeOfTheDynamics(base, hStop, c, points, 2e4, 10000);
    const auto ratio = [&](double h)  // u_s by stress over the constant-A layer's
    {
        NonLocalChute nl = base;
        nl.height = h;
        return surfaceVelocity(nonLocalChute(nl, points, beads, c))
               / surfaceVelocity(nonLocalChute(layer(h, 24.0, 0.25), points, beads, c));
    };
    EXPECT_NEAR(ratio(8.0 * hStop), 1.0, 0.02);
    EXPECT_LT(ratio(1.02 * hStop), 0.5);
}
