#ifndef GRANULAR_DIMENSIONLESS_GROUPS_HPP
#define GRANULAR_DIMENSIONLESS_GROUPS_HPP

#include "material.hpp"

namespace granular
{

// The paper's dimensionless groups. Shear rates in 1/s, pressures in Pa.
// Arguments are checked: negative rates or pressures throw InvalidParameter.

// gammaHat = gammaDot d / sqrt(k/(rho_s d)): binary collision time over shear time.
double dimensionlessShearRate(double shearRate, const Material& material);

// Inverse of dimensionlessShearRate.
double shearRateFromDimensionless(double gammaHat, const Material& material);

// I = gammaDot d / sqrt(p/rho_s); +infinity for p = 0 and gammaDot > 0, 0 for gammaDot = 0.
double inertialNumber(double shearRate, double pressure, const Material& material);

// Inverse of inertialNumber at fixed pressure: gammaDot = I sqrt(p/rho_s)/d.
double shearRateFromInertialNumber(double inertialNumber, double pressure, const Material& material);

// pHat = p d / k (also the mean overlap delta/d, to order one).
double dimensionlessPressure(double pressure, const Material& material);

// Inverse of dimensionlessPressure.
double pressureFromDimensionless(double pHat, const Material& material);

}  // namespace granular

#endif
