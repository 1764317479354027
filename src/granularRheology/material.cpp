#include "material.hpp"

#include "invalidParameter.hpp"

namespace granular
{

void validate(const Material& material)
{
    requirePositive("d", material.diameter);
    requirePositive("rhoS", material.solidDensity);
    requirePositive("k", material.stiffness);
}

}  // namespace granular
