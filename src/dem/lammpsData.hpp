#pragma once
// Writes the current configuration as a LAMMPS data file (atom_style sphere,
// triclinic box with zero tilt) so the reference engine can start from the
// very same packing.
#include "leesEdwardsBox.hpp"
#include "particles.hpp"

#include <string>

namespace dem {

// How the file lays the state out. By default the box is [0, L) and every
// atom has type 1 (granularShear, granularChute). `origin` shifts positions
// and box bounds (a silo writes its floor top at z = 0); with
// `frozenType2` the frozen particles (Particles::frozen) get atom type 2 and
// the file declares two types.
struct LammpsDataLayout {
    Vec3 origin{0, 0, 0};
    bool frozenType2 = false;
};

void writeLammpsData(const std::string& path, const Particles& particles, const LeesEdwardsBox& box,
                     double density, const LammpsDataLayout& layout = {});

} // namespace dem
