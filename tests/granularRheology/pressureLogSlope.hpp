#ifndef GRANULAR_TESTS_PRESSURE_LOG_SLOPE_HPP
#define GRANULAR_TESTS_PRESSURE_LOG_SLOPE_HPP

#include "pressureLaw.hpp"

#include <cmath>

// d ln pHat / d ln gammaHat at fixed phi by central differences of the law:
// the independent check of pressureRateExponent and of the regimes' slopes.
inline double pressureLogSlope(double phi, double gammaHat, const granular::ModelConstants& c)
{
    const double h = 1e-4;
    return (std::log(granular::blendedPressure(phi, gammaHat * std::exp(h), c))
            - std::log(granular::blendedPressure(phi, gammaHat * std::exp(-h), c))) / (2.0 * h);
}

#endif
