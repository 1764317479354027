#ifndef GRANULAR_LAYER_FLOW_HPP
#define GRANULAR_LAYER_FLOW_HPP

#include "localRheology.hpp"
#include "material.hpp"
#include "modelConstants.hpp"
#include "stressRatioLaw.hpp"

#include <functional>
#include <limits>
#include <vector>

namespace granular
{
namespace layerFlow
{

// Steady, fully developed flow of a granular layer 0 <= z <= height over a
// fixed bottom (u(0) = 0), where the shear stress tau(z) and the pressure p(z)
// are known from the momentum balance. At each height the law must carry the
// stress ratio tau/p_mean, p_mean = meanPressure(p) (p itself unless the
// continuum's p is read as the gradient-direction normal stress,
// ContinuumPressure): the local shear rate follows from the core's
// solveInertialNumber (0 where that ratio is below what the law can carry at
// rest), and u(z) from integrating it. These are the reference solutions the
// OpenFOAM tutorials are checked against.
struct Profile
{
    // pressure: the continuum's p; inertialNumber and stressRatio: the law's
    // I and tau/p_mean at p_mean (tau/p and I(p) at normalStressRatio 1).
    std::vector<double> z, velocity, shearRate, inertialNumber, pressure, stressRatio;
    double shearStressTop = 0.0;  // tau at the top of the layer [Pa]
};

// The OpenFOAM model's cap nu <= nuMax: the capped material carries
// tau = cappedShearStress(eta p, rho nuMax gammaDot, form). The hard cap's
// is min(eta p, rho nuMax gammaDot): where the law's viscosity would exceed
// the cap it shears at tau / (rho nuMax) instead (a static plug creeps); both
// branches rise with gammaDot, so the local shear rate is the larger of the
// law's and tau / (rho nuMax). The harmonic cap's lies below both branches:
// its shear rate is above both, found by bisection. An infinite nuMax is the law.
struct ViscosityCap
{
    double nuMax = std::numeric_limits<double>::infinity();  // [m2/s], > 0
    double bulkDensity = 1.0;                                 // [kg/m3], > 0
    CapForm form = CapForm::hard;                             // the model's capForm
};

// wellPosed: the well-posed form of the law (null: the paper's), as in the
// OpenFOAM model's regularisation entry; continuumPressure: which pressure p
// stands for, as the model's normalStressRatio entry.
// Throws std::domain_error where tau/p_mean exceeds the largest stress ratio the law can carry.
Profile integrate(const std::function<double(double)>& shearStress, const std::function<double(double)>& pressure,
                  double height, int points, const Material& material, const ModelConstants& constants,
                  const WellPosedForm* wellPosed = nullptr, const ViscosityCap& cap = {},
                  const ContinuumPressure& continuumPressure = {});

// Plane shear cell under gravity g: top plate at z = height moving at
// topVelocity and carrying pressure topPressure; tau is uniform and found so
// that u(height) = topVelocity; p = topPressure + rho g (height - z).
struct ShearCell
{
    double height, topPressure, topVelocity, gravity, bulkDensity;
    double nuMax = std::numeric_limits<double>::infinity();  // the model's cap [m2/s] (infinite: the law)
    ContinuumPressure continuumPressure{};                    // the model's normalStressRatio (default 1)
    CapForm capForm = CapForm::hard;                          // the model's capForm
};
Profile shearCell(const ShearCell& cell, int points, const Material& material, const ModelConstants& constants,
                  const WellPosedForm* wellPosed = nullptr);

// Layer of depth height on a rough incline at angle theta (radians) with a
// free surface at z = height: tau = rho g sin(theta) (height - z),
// p = rho g cos(theta) (height - z) (the Bagnold problem).
struct Chute
{
    double height, angle, gravity, bulkDensity;
    double nuMax = std::numeric_limits<double>::infinity();  // the model's cap [m2/s] (infinite: the law)
    ContinuumPressure continuumPressure{};                    // the model's normalStressRatio (default 1)
    CapForm capForm = CapForm::hard;                          // the model's capForm
};
Profile chute(const Chute& chute, int points, const Material& material, const ModelConstants& constants,
              const WellPosedForm* wellPosed = nullptr);

// Plane channel of width H between two fixed walls, driven by a uniform body
// force per unit mass f along the walls at a uniform pressure p (the granular
// Bingham-Poiseuille problem). The profile is symmetric; this is its lower
// half, wall at z = 0, centreline at z = H/2: tau = rho f (H/2 - z), p = p0.
// Where tau/p is below what the law carries at rest (|z - H/2| < etaS p0 /
// (rho f) for the paper's law) the material moves as a plug at the
// centreline velocity.
struct Channel
{
    double width, pressure, acceleration, bulkDensity;
    double nuMax = std::numeric_limits<double>::infinity();  // the model's cap [m2/s] (infinite: the law)
    ContinuumPressure continuumPressure{};                    // the model's normalStressRatio (default 1)
    CapForm capForm = CapForm::hard;                          // the model's capForm
};
Profile channel(const Channel& channel, int points, const Material& material, const ModelConstants& constants,
                const WellPosedForm* wellPosed = nullptr);

}  // namespace layerFlow
}  // namespace granular

#endif
