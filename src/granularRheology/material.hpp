#ifndef GRANULAR_MATERIAL_HPP
#define GRANULAR_MATERIAL_HPP

namespace granular
{

// The grain properties the paper scales with (SI units).
struct Material
{
    double diameter;     // d [m]
    double solidDensity; // rho_s [kg/m^3]
    double stiffness;    // k = k_n, normal contact spring stiffness [N/m]
};

// Throws InvalidParameter unless every property is finite and positive.
void validate(const Material& material);

}  // namespace granular

#endif
