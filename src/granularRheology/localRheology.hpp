#ifndef GRANULAR_LOCAL_RHEOLOGY_HPP
#define GRANULAR_LOCAL_RHEOLOGY_HPP

#include "material.hpp"
#include "modelConstants.hpp"
#include "pressureLaw.hpp"
#include "stressRatioLaw.hpp"

namespace granular
{

// Which pressure a continuum's p stands for. The law is measured against the
// mean pressure p_mean = tr(sigma)/3, but sigma = p (I - eta S) has no
// normal-stress differences, so its p may instead be read as the normal stress
// in the gradient direction, as a chute's momentum balance fixes it
// (tau / sigma_zz = tan theta). r = sigma_gradient / p_mean maps one onto the
// other: the law is evaluated at p_mean = p / r and the continuum carries
// tau = eta(I(p / r), gammaHat) p / r. It lives here, next to Regularisation,
// rather than in ModelConstants: it is not a constant of eta(I) or of the
// pressure law, which granularFit fits against the mean pressure and writes
// to the fitted dictionary, but how a continuum reads its p; it is measured
// apart (sigma_zz/p of the DEM in simple shear).
struct ContinuumPressure
{
    // r; 1 (the default) is the paper's reading: p is the mean pressure.
    double normalStressRatio = 1.0;
};
// Throws InvalidParameter("normalStressRatio") outside (0.5, 2]: with no
// tensile normal stress sigma_gradient <= 3 p_mean, and our DEM gives
// sigma_zz/p = 1.03-1.06 (sigma_yy/p = 0.86-0.91) in simple shear and the
// chute; the range leaves room for any measured r while catching a
// percentage (5 for 5 %) or a mistyped value.
void validate(const ContinuumPressure& continuumPressure);
// The mean pressure p / r the law is evaluated at, for a continuum pressure p.
double meanPressure(double pressure, const ContinuumPressure& continuumPressure);

// The law evaluated at one point of a continuum, from its shear rate
// gammaDot = 2|D| [1/s] and its pressure p [Pa] (the law's pressure is
// meanPressure(p); I, pHat and phi are the law's at that pressure).
struct LocalState
{
    double inertialNumber;  // I
    double gammaHat;        // dimensionless shear rate
    double pHat;            // p_mean d/k
    double eta;             // stress ratio eta(I, gammaHat) = tau / p_mean
    double phi;             // the solid fraction the pressure law infers (dilatancy)
    Regime regime;          // dominant regime of the pressure law at (phi, gammaHat)
};
// wellPosed: evaluate the well-posed form of the stress-ratio law (null: the paper's).
LocalState localState(double shearRate, double pressure, const Material& material, const ModelConstants& constants,
                      const WellPosedForm* wellPosed = nullptr, const ContinuumPressure& continuumPressure = {});

// How the cap joins the law. hard: nu = min(nu_law, nuMax), the stress
// min(eta p, rho nuMax gammaDot), with a kink where they cross. harmonic:
// nu = 1 / (1/nu_law + 1/nuMax), the stress (1/(eta p) + 1/(rho nuMax
// gammaDot))^-1, smooth in gammaDot and p (a Papanastasiou-like cap): a
// static zone's stress then rises with gammaDot all the way to the law's,
// where the hard cap switches between two branches from one step to the
// next. Its price: nu falls below the law's by the factor 1/(1 + nu_law/nuMax)
// also where the material flows (relative error nu_law/nuMax), and the
// crossover is at nuMax/2.
enum class CapForm
{
    hard,
    harmonic
};
// The stress the capped material carries, from the law's stress eta p and the
// Newtonian one rho nuMax gammaDot (both >= 0); <= both, never overflows.
double cappedShearStress(double lawStress, double newtonianStress, CapForm form);

// How a continuum solver keeps the viscosity of a yield-stress law finite.
// The viscosity eta p / (rho gammaDot) diverges where gammaDot -> 0 (static
// zones) and vanishes where p -> 0 (free surfaces): gammaDot is taken as at
// least gammaDotMin, p as at least 0, eta as at least 0, and the result is
// clipped to [nuMin, nuMax].
struct Regularisation
{
    double gammaDotMin;  // [1/s], > 0
    double nuMin;         // [m^2/s], >= 0
    double nuMax;         // [m^2/s], > nuMin
    // [Pa], >= 0: the law sees max(p, pressureMin). In a static zone the
    // capped law is a Stokes fluid of viscosity nuMax whose pressure carries
    // viscous parts ~ rho nuMax |grad U|: at a large cap numerical noise in U
    // drives it below zero, the law's viscosity to zero there and the zone
    // to flow. A floor of about one grain's weight per area (rho g d) keeps
    // such a zone at the cap and adds a yield stress of at most etaS
    // pressureMin (0: the law as it is).
    double pressureMin = 0.0;
    CapForm capForm = CapForm::hard;  // how nu joins nuMax (above)
};
void validate(const Regularisation& regularisation);

// Regularised kinematic viscosity nu = eta(I, gammaHat) p_mean / (rho gammaDot) [m^2/s]
// for bulk density rho [kg/m^3], p_mean = meanPressure(p); finite for every finite input.
double kinematicViscosity(double shearRate, double pressure, double bulkDensity, const Material& material,
                          const ModelConstants& constants, const Regularisation& regularisation,
                          const WellPosedForm* wellPosed = nullptr, const ContinuumPressure& continuumPressure = {});

// The shear rate at which the law's viscosity reaches the cap nuMax at
// pressure p: below it the regularised material is Newtonian (the hard cap's
// kink; the harmonic cap gives nuMax/2 there). (Solves
// eta(gammaDot) p_mean / (rho gammaDot) = nuMax by fixed-point iteration; eta
// varies slowly with gammaDot there.) 0 for max(p, pressureMin) <= 0.
double shearRateAtViscosityCap(double pressure, double bulkDensity, const Material& material,
                               const ModelConstants& constants, const Regularisation& regularisation,
                               const WellPosedForm* wellPosed = nullptr,
                               const ContinuumPressure& continuumPressure = {});

}  // namespace granular

#endif
