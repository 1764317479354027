#ifndef GRANULAR_NON_LOCAL_FLUIDITY_HPP
#define GRANULAR_NON_LOCAL_FLUIDITY_HPP

// The non-local (granular fluidity) extension of the law: Kamrin & Koval,
// PRL 108, 178301 (2012); Henann & Kamrin, PNAS 110, 6730 (2013); the
// dynamic form of Kamrin & Henann, Soft Matter 11, 179 (2015). Pointwise
// functions, so that a finite-volume solver calls them per cell and per face
// and a 1-D reference per node. (C++11: included by the OpenFOAM model.)
//
// The fluidity g = gammaDot / mu [1/s] (gammaDot = 2|D|, mu = |tau| / p_mean
// the law's stress ratio) obeys
//
//     t0 dg/dt = A^2 d^2 lap g + s(g),   s(g) = g (mu - etaG(gammaDot = mu g)),     (1)
//
// etaG = max(eta, mu_s): the law (paper's or well-posed form, softness
// included) evaluated at the shear rate mu g the fluidity carries, at the
// point's pressure, and never below the yield ratio mu_s. For the linear law
// eta = mu_s + b I of Kamrin & Henann, I = mu g d sqrt(rho_s / p), (1) is
// their equation, t0 dg/dt = A^2 d^2 lap g - (mu_s - mu) g - b mu
// sqrt(rho_s d^2 / p) g^2, term by term; written with the law itself, the
// homogeneous steady state s(g) = 0 is g = 0 or g = g_loc, the local law's
// shear rate over mu, whatever the law's form. t0 sets only how fast g
// relaxes, neither steady states nor h_stop.
//
// The yield ratio mu_s. Below it the local fluidity is zero and g = 0 is a
// stable homogeneous state; the linearisation of s at g = 0 is (mu - mu_s) g.
// mu_s = etaS, the hard-particle law's eta(I -> 0), for every form of the law:
// - the paper's law is etaS at I = 0; with softness it dips below etaS on its
//   low-rate weakening branch (by ~alpha2 sqrt(pHat) I, 1e-6 at chute
//   pressures), a branch that is ill posed anyway, which etaG cuts off;
// - the well-posed form has no yield stress (eta -> 0 logarithmically as
//   I -> 0: it creeps below etaS), so taken literally g = 0 would be unstable
//   at every mu > 0 and no layer would ever stop. Its purpose was to make the
//   local law well posed; with the non-local term the yield is kept at the
//   value the DEM measures (etaS is the fit's quasi-static yield ratio), and
//   above it g_loc is the well-posed form's own inverse (etaG = eta there).
//
// Stopping of a uniform layer (the closed form of stoppingHeight below). A
// layer 0 <= z <= h on a rough incline has tau / sigma_zz = tan theta at
// every depth, so mu = r tan theta (r = normalStressRatio) is uniform; at
// the base g = 0 (the rough base is a sink of fluidity), at the free surface
// dg/dz = 0 (no fluidity flux into the air). Linearised about g = 0 (s'(0) =
// mu - mu_s, whatever the pressure), (1) reads t0 dg/dt = A^2 d^2 g'' +
// (mu - mu_s) g; its modes sin(k z) with cos(k h) = 0, k = (2n + 1) pi/(2h),
// grow at rate (mu - mu_s - A^2 d^2 k^2)/t0. The slowest decaying one, k =
// pi/(2h), grows if and only if h > h_stop with
//
//     h_stop = (pi/2) A d / sqrt(mu - mu_s)     (mu > mu_s; infinite otherwise).
//
// Below h_stop the only steady state is g = 0: multiply the steady (1) by g
// and integrate, A^2 d^2 int g'^2 = int g^2 (mu - etaG) <= (mu - mu_s) int g^2
// (etaG >= mu_s), while g(0) = 0 gives int g'^2 >= (pi/(2h))^2 int g^2
// (Wirtinger): for h < h_stop that forces g = 0. So the model has no
// hysteresis: h_start = h_stop.

#include "localRheology.hpp"
#include "material.hpp"
#include "modelConstants.hpp"
#include "stressRatioLaw.hpp"

namespace granular
{

// The constants the non-local extension adds to the law.
struct NonLocalConstants
{
    double amplitude;  // A, the non-local amplitude: A = 0 is the local law
};
// Throws InvalidParameter("amplitude") outside [0, 10] (published values for
// glass beads are 0.3-0.9; 10 catches a length in diameters given for A).
void validate(const NonLocalConstants& nonLocal);

// mu_s: etaS (see above).
double nonLocalYieldRatio(const ModelConstants& constants);

// Optional: a rate-weakening fluidity law near rest (off by default). The
// stress ratio the fluidity carries becomes
//
//     etaG(I) = max(eta(I), mu_s) + excess exp(-I / inertialNumber),        (4)
//
// I = mu g d sqrt(rho_s / p_mean): at rest the layer holds mu_s + excess (the
// static friction, mu_start), its flowing branch needs less (the minimum of
// (4), mu_min), as in the non-monotonic mu(I) of DeGiuli & Wyart (PNAS 114,
// 9284, 2017) and the frictional hysteresis of Edwards, Russell, Johnson &
// Gray (JFM 875, 2019). s(g) of (1) is then bistable for mu_min < mu < mu_s
// + excess (g = 0 and the flowing branch both stable, an unstable state in
// between): a layer at rest starts only above h_start (the linear threshold
// (3) with mu_s + excess in place of mu_s: startingHeight), a flowing one
// stops below h_stop < h_start, the saddle-node of the flowing branch (no
// closed form: layerFlow's nonLocalChuteStoppingHeight). The transition is
// discontinuous: the flowing branch ends at a finite velocity, set by where
// the term acts (I ~ inertialNumber; validation/nonLocal measures it against
// the DEM's chutes). excess = 0 is (1)
// exactly, whatever inertialNumber. The local law (localFluidity, the
// OpenFOAM model's viscosity) is not changed: the term enters s(g) only.
struct RateWeakening
{
    double excess;          // Delta = mu_start - mu_s, [0, 1]; 0: off
    double inertialNumber;  // I_w, the inertial number over which it fades, (0, 1] (any value when off)
};
// Throws InvalidParameter("weakening", ...) or ("weakeningInertialNumber", ...).
void validate(const RateWeakening& weakening);
// The term Delta exp(-I / I_w) of (4) at inertial number I >= 0 (0 at I = inf).
double rateWeakeningTerm(double inertialNumber, const RateWeakening& weakening);
// mu_s + excess: the stress ratio above which g = 0 is linearly unstable.
double restingYieldRatio(const ModelConstants& constants, const RateWeakening& weakening);

// Optional: a cooperativity amplitude that falls as the fluidity flows faster
// (off by default). The diffusion term of (1) becomes div(D(g) grad g) with
//
//     D(g) = d^2 (A^2 + (A_rest^2 - A^2) exp(-I_g / I_A)),                   (5)
//
// I_g = mu g d sqrt(rho_s / p_mean) the inertial number the fluidity carries
// (inf at p_mean = 0): A_rest at rest, A in fast flow. Why: the DEM's
// flowing chutes follow a short cooperativity length (A ~ 0.27) down to
// their h_stop, which needs a long one at rest (A ~ 1.2 with A constant);
// validation/nonLocal measures it. At g = 0 (5) is A_rest, so the linear
// threshold of the rest state is (3) with A_rest (startingHeight: a layer at
// rest starts above it); the flowing branch, whose base layer carries A_rest
// and whose bulk A, ends at a saddle-node below it (h_stop, no closed form:
// layerFlow's nonLocalChuteStoppingHeight) at a finite velocity. In the
// divergence form the falling D also adds D'(g) |grad g|^2 <= 0, a sink of
// fluidity where g varies steeply (at a rough base). A_rest = 0 (off) or
// A_rest = A is (1) exactly. The local law is not changed.
//
// Its variant by stress (stress sigma_A > 0): x = I_g p_mean / sigma_A in
// place of I_g / I_A in (5), i.e. x = mu g d sqrt(rho_s p_mean) / sigma_A.
// Why: at one angle I is nearly the same in a thin and a thick layer (mu
// sets it), so (5) cannot tell a thin layer near h_stop from a thick one far
// above it; the DEM's layers stop at a Froude number u / sqrt(g h) ~ I h / d
// (validation/nonLocal/froude.py), and in a layer h ~ p / (rho g): I p is a
// local form of it. sigma_A is a stress of the order of rho_s g d. At p_mean
// = 0 (a free surface) x = 0: D = A_rest^2 d^2.
struct FlowDependentAmplitude
{
    double restingAmplitude;  // A_rest in [A, 10]; 0: off (D = A^2 d^2)
    double inertialNumber;    // I_A in (0, 1] (unused where stress > 0)
    double stress;            // sigma_A [Pa], finite, >= 0; 0: the variable is I_g / I_A
};
// Throws InvalidParameter("restingAmplitude", ...) outside [0, 10] or in
// (0, A), ("amplitudeInertialNumber", ...) outside (0, 1], on or off, or
// ("amplitudeStress", ...) negative or not finite.
void validate(const FlowDependentAmplitude& dependence, const NonLocalConstants& nonLocal);
// A_rest where the dependence is on, else A.
double restingAmplitude(const NonLocalConstants& nonLocal, const FlowDependentAmplitude& dependence);
// D(g) of (5) [m^2] and dD/dg [m^2 s] at a fluidity g >= 0 (< 0 taken as 0),
// stress ratio mu and continuum pressure p (as for fluiditySource); A^2 d^2
// and 0 where the dependence is off or (by I_A) p_mean = 0; finite for every
// finite input (by I_A, where p_mean is so small that I_g is infinite for any
// g > 0, D is A_rest^2 d^2 at g = 0 and A^2 d^2 above, with slope 0).
struct FluidityDiffusion
{
    double value;       // D [m^2]
    double derivative;  // dD/dg [m^2 s]
};
FluidityDiffusion fluidityDiffusion(double fluidity, double stressRatio, double pressure,
                                    const NonLocalConstants& nonLocal, const FlowDependentAmplitude& dependence,
                                    const Material& material, const ContinuumPressure& continuumPressure = {});
// The mean of D(g) of (5) over the fluidities between g1 and g2 (>= 0; < 0 taken as 0) at one stress ratio
// and pressure [m^2]: (Phi(g2) - Phi(g1)) / (g2 - g1), Phi(g) = int_0^g D, in closed form; D(g1) where g1 =
// g2. Why: a face between two cells (or a cell and a wall) passes the flux D grad g; where D depends on g
// (Kirchhoff), the steady flux through it is exactly (Phi(g2) - Phi(g1)) / distance. A mesh face that
// takes the mean of its sides' D instead gives a wall at g = 0 the resting D over half a cell: a sink of
// fluidity that falls only as the cell does (first order; validation/nonLocal/openFoamChain).
double fluidityDiffusionSecant(double fluidity1, double fluidity2, double stressRatio, double pressure,
                               const NonLocalConstants& nonLocal, const FlowDependentAmplitude& dependence,
                               const Material& material, const ContinuumPressure& continuumPressure = {});

// The local fluidity g_loc = gammaDot_loc / mu [1/s] at stress ratio mu =
// |tau| / p_mean >= 0 and continuum pressure p [Pa] (the law's pressure is
// meanPressure(max(p, 0))): gammaDot_loc from the core's inverse of the law
// (solveInertialNumber); 0 for mu <= mu_s and at p <= 0; +inf where mu
// reaches the largest stress ratio the law can carry (no local steady flow).
double localFluidity(double stressRatio, double pressure, const Material& material, const ModelConstants& constants,
                     const WellPosedForm* wellPosed = nullptr, const ContinuumPressure& continuumPressure = {});

// The cooperativity length xi = A d / sqrt|mu - mu_s| [m], smoothly capped:
//     xi = A d ((mu - mu_s)^2 + floor^2)^(-1/4),
// C-infinity in mu, at most A d / sqrt(floor) (100 A d at the default floor
// 1e-4), and within (floor / (mu - mu_s))^2 / 4 of the uncapped length
// (2.5e-5 relative at |mu - mu_s| = 0.01). It does not enter (1), which has
// A^2 d^2 alone; it is the length over which g relaxes to g_loc (the steady
// form of Kamrin & Koval, lap g = (g - g_loc)/xi^2, is (1) linearised about
// g_loc for Kamrin & Henann's linear law), reported against a scene's size.
// For another law (1) linearised about g_loc relaxes over A d / sqrt(I
// eta'(I)) instead (s'(g_loc) = -I eta'(I), which is mu - mu_s only for the
// linear law); for the hard law at mu = 0.466 (beta1 = 1.5) that is 0.93 xi.
constexpr double cooperativityStressRatioFloor = 1e-4;
double cooperativityLength(double stressRatio, const NonLocalConstants& nonLocal, const Material& material,
                           const ModelConstants& constants, double stressRatioFloor = cooperativityStressRatioFloor);

// The diffusion coefficient of (1), A^2 d^2 [m^2].
double fluidityDiffusivity(const NonLocalConstants& nonLocal, const Material& material);

// s(g) of (1) at one point and its linearisations, for a fluidity g [1/s]
// (g < 0, e.g. solver noise, is taken as 0), stress ratio mu >= 0 and
// continuum pressure p (p < 0 taken as 0). value and derivative: s and ds/dg
// (Newton). explicitPart and implicitCoefficient: Su >= 0 and Sp <= 0 with
// s(g') ~ Su + Sp g' near g' = g and Su + Sp g = s(g) exactly: the Newton
// linearisation where it has those signs, else Su = mu g, Sp = -etaG
// (Picard). An implicit update (1 - dt Sp / t0 - diffusion) g' = g_old + dt Su
// / t0 is then an M-matrix with a non-negative right-hand side: g' >= 0.
// At g = 0 the derivative is mu - mu_s for every p, also p = 0, where any g >
// 0 has I = inf and s(g) = g (mu - eta(I = inf)): the limit p -> 0 taken
// after g -> 0.
struct FluiditySource
{
    double value;                // s(g) [1/s]
    double derivative;           // ds/dg [-]
    double explicitPart;         // Su >= 0 [1/s]
    double implicitCoefficient;  // Sp <= 0 [-]
};
FluiditySource fluiditySource(double fluidity, double stressRatio, double pressure, const Material& material,
                              const ModelConstants& constants, const WellPosedForm* wellPosed = nullptr,
                              const ContinuumPressure& continuumPressure = {},
                              const RateWeakening& weakening = RateWeakening{0.0, 1.0});

// The stress ratio the fluidity g implies for the law, etaG(mu g) of (1)
// (>= mu_s; (4) with a rate weakening; g and p as for fluiditySource).
double fluidityStressRatio(double fluidity, double stressRatio, double pressure, const Material& material,
                           const ModelConstants& constants, const WellPosedForm* wellPosed = nullptr,
                           const ContinuumPressure& continuumPressure = {},
                           const RateWeakening& weakening = RateWeakening{0.0, 1.0});

// A base that is a partial sink of fluidity: the Robin condition
//
//     g = l_b dg/dn   at the base (n: the normal into the layer),           (2)
//
// l_b = baseLength d, baseLength >= 0 in grain diameters: 0 is g = 0, +inf a
// zero gradient. It is the fluidity's extrapolation length: g extrapolated
// linearly vanishes l_b below the base. The layer's linearised modes are
// cos(k (h - z)) (dg/dz = 0 at the surface) with (2) at z = 0: cot(k h) =
// l_b k. The slowest, k h in (0, pi/2], grows iff h > h_stop with
//
//     h_stop = xi atan(xi / l_b),   xi = A d / sqrt(mu - mu_s),              (3)
//
// (pi/2) xi at l_b = 0, ~ (pi/2) xi - l_b for l_b << xi (the base moved down
// by l_b), ~ xi^2 / l_b for l_b >> xi, 0 at l_b = inf. The energy argument
// above holds with the boundary term -A^2 d^2 g(0)^2 / l_b <= 0 added, the
// Robin eigenvalue k^2 in place of (pi/(2h))^2: no steady flow below h_stop,
// no hysteresis.
// Throws InvalidParameter("baseLength") outside [0, inf] (NaN).
void validateBaseLength(double baseLength);

// h_stop of a uniform layer (above; (3) with l_b = baseLength d) at stress
// ratio mu [m]: +inf for mu <= mu_s, 0 for A = 0 or baseLength = inf.
double stoppingHeight(double stressRatio, const NonLocalConstants& nonLocal, const Material& material,
                      const ModelConstants& constants, double baseLength = 0.0);
// Its inverse: the stress ratio mu_s + (x A d / h)^2 below which a layer of
// height h > 0 [m] stops, x in (0, pi/2] the root of x tan x = h / l_b (pi/2
// at l_b = 0); mu_s itself at baseLength = inf.
double stoppingStressRatio(double height, const NonLocalConstants& nonLocal, const Material& material,
                           const ModelConstants& constants, double baseLength = 0.0);

// With a rate weakening (4): the height above which a layer at rest starts
// to flow, the linear threshold (3) with mu_s + excess in place of mu_s
// (+inf for mu <= mu_s + excess: such a layer never starts); stoppingHeight
// itself at excess = 0.
double startingHeight(double stressRatio, const NonLocalConstants& nonLocal, const Material& material,
                      const ModelConstants& constants, const RateWeakening& weakening, double baseLength = 0.0);

// The kinematic viscosity of the fluidity, nu = p_mean / (rho g) [m^2/s]
// (tau = rho nu gammaDot = mu p_mean), with the Regularisation's floor
// pressureMin and cap: hard, min(nuMax, max(nuMin, nu)); harmonic,
// max(nuMin, 1 / (1/nu + 1/nuMax)). g = 0 gives the cap (the hard one) or
// nuMax (harmonic); finite for every finite input, no division by zero.
double fluidityViscosity(double fluidity, double pressure, double bulkDensity, const Regularisation& regularisation,
                         const ContinuumPressure& continuumPressure = {});

// What a solver that knows the viscosity nu [m^2/s] and the shear rate
// gammaDot [1/s] of its momentum equation (not tau) hands to (1): the stress
// ratio mu = |tau| / p_mean = rho nu gammaDot / p_mean of that stress, at
// most maxStressRatio (finite, > 0: the bound keeps mu finite where p_mean
// is tiny), and 0 where p_mean <= 0 (no contact pressure: no ratio).
// gammaDot < 0 is taken as 0; p_mean = meanPressure(max(p, 0)).
double viscousStressRatio(double viscosity, double shearRate, double pressure, double bulkDensity,
                          double maxStressRatio, const ContinuumPressure& continuumPressure = {});

// The fluidity of a viscosity: g = p_mean / (rho nu) [1/s], gammaDot / mu of
// a material of viscosity nu (the inverse of fluidityViscosity without its
// floor and cap), e.g. to start (1) from a local model's viscosity. 0 where
// p_mean <= 0; nu > 0 (InvalidParameter "viscosity") where p_mean > 0.
double viscosityFluidity(double viscosity, double pressure, double bulkDensity,
                         const ContinuumPressure& continuumPressure = {});

}  // namespace granular

#endif
