#ifndef GRANULAR_TESTS_NO_FLOATING_POINT_TRAP_HPP
#define GRANULAR_TESTS_NO_FLOATING_POINT_TRAP_HPP

#include "pressureLaw.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <string>

// FOAM_SIGFPE: no division by zero, invalid operation or overflow in the law,
// its inverse, its weights or its rate exponent, at phiC, at rest and for tiny
// pressures, for the constants c of a form of the pressure law (label names
// them in the failure message).
inline void expectNoFloatingPointTrap(const granular::ModelConstants& c, const std::string& label)
{
    using namespace granular;
    for (double phi : {c.phiC, c.phiC + 1e-15, 0.6, 0.7})
        for (double gammaHat : {0.0, 1e-300, 1e-8, 1.0})
        {
            std::feclearexcept(FE_ALL_EXCEPT);
            const double p = blendedPressure(phi, gammaHat, c);
            const RegimeWeights w = regimeWeights(phi, gammaHat, c);
            const double exponent = pressureRateExponent(phi, gammaHat, c);
            const double back = volumeFraction(p, gammaHat, c);
            const double tiny = volumeFraction(1e-300, gammaHat, c);
            EXPECT_EQ(std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW), 0)
                << label << " phi " << phi << " gammaHat " << gammaHat;
            EXPECT_TRUE(std::isfinite(p) && std::isfinite(w.quasiStatic) && std::isfinite(exponent)
                        && std::isfinite(back) && std::isfinite(tiny))
                << label << " phi " << phi << " gammaHat " << gammaHat;
        }
}

#endif
