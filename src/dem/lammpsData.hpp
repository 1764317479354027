#pragma once
// Writes the current configuration as a LAMMPS data file (atom_style sphere,
// triclinic box with zero tilt) so the reference engine can start from the
// very same packing.
#include "leesEdwardsBox.hpp"
#include "particles.hpp"

#include <string>

namespace dem {

void writeLammpsData(const std::string& path, const Particles& particles, const LeesEdwardsBox& box,
                     double density);

} // namespace dem
