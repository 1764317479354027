#include "dimensionlessGroups.hpp"

#include "invalidParameter.hpp"

#include <cmath>
#include <limits>

namespace granular
{

namespace
{
// sqrt(k/(rho_s d)): the inverse binary collision time scale.
double collisionRate(const Material& m)
{
    return std::sqrt(m.stiffness / (m.solidDensity * m.diameter));
}
}  // namespace

double dimensionlessShearRate(double shearRate, const Material& material)
{
    requireNonNegative("shear rate", shearRate);
    return shearRate * material.diameter / collisionRate(material);
}

double shearRateFromDimensionless(double gammaHat, const Material& material)
{
    requireNonNegative("gammaHat", gammaHat);
    return gammaHat * collisionRate(material) / material.diameter;
}

double inertialNumber(double shearRate, double pressure, const Material& material)
{
    requireNonNegative("shear rate", shearRate);
    requireNonNegative("pressure", pressure);
    if (shearRate == 0.0) return 0.0;
    // p = 0, or so small that p/rhoS underflows to 0 (no division by zero:
    // OpenFOAM traps it).
    const double pressureVelocity = std::sqrt(pressure / material.solidDensity);
    if (pressureVelocity == 0.0) return std::numeric_limits<double>::infinity();
    return shearRate * material.diameter / pressureVelocity;
}

double shearRateFromInertialNumber(double I, double pressure, const Material& material)
{
    requireNonNegative("I", I);
    requireNonNegative("pressure", pressure);
    return I * std::sqrt(pressure / material.solidDensity) / material.diameter;
}

double dimensionlessPressure(double pressure, const Material& material)
{
    requireNonNegative("pressure", pressure);
    return pressure * material.diameter / material.stiffness;
}

double pressureFromDimensionless(double pHat, const Material& material)
{
    requireNonNegative("pHat", pHat);
    return pHat * material.stiffness / material.diameter;
}

}  // namespace granular
