#ifndef GRANULAR_NON_LOCAL_CHUTE_HPP
#define GRANULAR_NON_LOCAL_CHUTE_HPP

#include "layerFlow.hpp"
#include "nonLocalFluidity.hpp"

#include <vector>

namespace granular
{
namespace layerFlow
{

// The inclined layer of layerFlow::chute with the non-local law
// (nonLocalFluidity.hpp): tau = rho g sin(theta) (h - z) and sigma_zz = rho g
// cos(theta) (h - z) from the momentum balance, so mu = r tan(theta) at every
// depth (r = normalStressRatio, the law at p_mean = sigma_zz / r), and the
// fluidity g(z) solves
//     t0 dg/dt = A^2 d^2 g'' + s(g),   dg/dz = 0 at the free surface z = h,
// at the base g = 0 (zero: the rough base as a perfect sink of fluidity),
// dg/dz = 0 (zeroGradient: no sink, no stopping height) or g = l_b dg/dz
// (robin, l_b = baseLength d > 0: a partial sink; h_stop from the core's
// closed form (3) of nonLocalFluidity.hpp). u(z) = int_0^z mu g dz' (no
// slip at the base). Finite differences on `points` equidistant nodes
// (second order; the surface condition, and the base's unless it is g = 0,
// through a mirrored ghost node: g_-1 = g_1 - 2 dz g_0 / l_b for robin).
enum class BaseFluidity
{
    zero,
    zeroGradient,
    robin
};

struct NonLocalChute
{
    double height, angle, gravity, bulkDensity;  // [m], [rad], [m/s2], [kg/m3]
    NonLocalConstants nonLocal{0.0};
    ContinuumPressure continuumPressure{};
    BaseFluidity base = BaseFluidity::zero;
    double baseLength = 0.0;  // l_b / d of the robin base, (0, inf] (InvalidParameter "base length")
    // The optional rate weakening of s(g) near rest ((4) of nonLocalFluidity.hpp); {0, 1}: off.
    RateWeakening weakening{0.0, 1.0};
    // The optional flow-dependent amplitude ((5) of nonLocalFluidity.hpp: D(g), divergence form, the face's D
    // the mean of its nodes'); {0, 1}: off.
    FlowDependentAmplitude amplitudeDependence{0.0, 1.0, 0.0};
};

// Whether the chute's source or diffusion makes the flowing branch end at a saddle-node (a weakening or a
// flow-dependent amplitude): then h_stop has no closed form.
bool chuteIsBistable(const NonLocalChute& chute);

// The base's l_b / d as the core's closed form takes it: 0 (zero), inf
// (zeroGradient), baseLength (robin).
double chuteBaseLength(const NonLocalChute& chute);

struct NonLocalProfile
{
    Profile profile;                     // z, velocity, shearRate, inertialNumber, pressure, stressRatio
    std::vector<double> fluidity;        // g [1/s]
    std::vector<double> localFluidity;   // g_loc [1/s] (the local law: A = 0)
    bool flowing = false;                // g > 0 somewhere (h > h_stop)
    int iterations = 0;                  // Newton (pseudo-transient) iterations of the steady solve
    // Linearly stable (every eigenvalue of the steady equation's Jacobian < 0, by a Sturm count):
    // with a rate weakening the bistable source has unstable steady states too.
    bool stable = true;
};

// The steady layer, by Newton's method with pseudo-transient continuation
// from the local fluidity (which follows the stable branch: flowing above
// h_stop, g = 0 below), converged to max|residual| < 1e-12 of the local
// source scale. A = 0 is the local law itself (no boundary condition: the
// equation is algebraic). Throws std::domain_error where mu exceeds the
// largest stress ratio the law can carry, InvalidParameter for bad settings.
NonLocalProfile nonLocalChute(const NonLocalChute& chute, int points, const Material& material,
                              const ModelConstants& constants, const WellPosedForm* wellPosed = nullptr);

// With a rate weakening or a flow-dependent amplitude (chuteIsBistable): the steady solve starts from the local fluidity
// (above the flowing branch) and follows the pseudo-time dynamics down to the
// flowing branch, the lowering protocol; if it ends on an unstable state it is
// repeated with the pseudo-time step held at most 1 / max|ds/dg| (t0 = 1 s)
// until it reaches a stable one. h_stop is then the height below which that
// flowing branch does not exist (the saddle-node of the branch), found by
// bisection in h to relative tolerance `tolerance` on [lower, upper] [m]
// (flowing at upper, else +inf; at rest at lower, else lower); with a
// weakening, a layer whose steady solve does not converge counts as stopping
// (no steady flowing state found). Without a
// weakening this is the closed form's h_stop (to the tolerance and the grid).
double nonLocalChuteStoppingHeight(const NonLocalChute& chute, int points, const Material& material,
                                   const ModelConstants& constants, const WellPosedForm* wellPosed, double lower,
                                   double upper, double tolerance = 1e-4);
// The height above which a layer at rest starts (the linear threshold of g =
// 0: startingHeight of the core, at A_rest with a flow-dependent amplitude)
// [m]; +inf at mu <= mu_s + excess.
double chuteStartingHeight(const NonLocalChute& chute, const Material& material, const ModelConstants& constants);

// The time-dependent fluidity at the steady stresses (the layer's momentum
// balance taken as quasi-static, as in the linear stability analysis):
// implicit Euler of the equation above with the core's bounded
// linearisation (g >= 0 at every step), t0 = timeScale [s], `steps` steps of
// duration / steps from `initialFluidity` (one value per node).
struct FluidityEvolution
{
    std::vector<double> time;              // [s]
    std::vector<double> surfaceVelocity;   // [m/s]
    std::vector<double> maximumFluidity;   // [1/s]
    NonLocalProfile final;                 // at the end (iterations = 0)
};
FluidityEvolution evolveNonLocalChute(const NonLocalChute& chute, const std::vector<double>& initialFluidity,
                                      double timeScale, double duration, int steps, const Material& material,
                                      const ModelConstants& constants, const WellPosedForm* wellPosed = nullptr);

// The layer's stress ratio r tan(theta) and its stopping height (the core's
// closed form at the chute's base condition) [m]; +inf below the yield ratio,
// 0 for a zero-gradient base.
double chuteStressRatio(const NonLocalChute& chute);
double chuteStoppingHeight(const NonLocalChute& chute, const Material& material, const ModelConstants& constants);
// The angle [rad] below which a layer of the chute's height stops.
double chuteStoppingAngle(const NonLocalChute& chute, const Material& material, const ModelConstants& constants);

}  // namespace layerFlow
}  // namespace granular

#endif
