#pragma once
// LAMMPS data files (atom_style sphere, orthogonal box written as triclinic
// with zero tilt): written so the reference engine can start from the very
// same packing, and read back so a run can continue from a saved state
// (ours or LAMMPS's write_data).
#include "leesEdwardsBox.hpp"
#include "particles.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace dem {

// How the file lays the state out. By default the box is [0, L) and every
// atom has type 1 (granularShear, granularChute). `origin` shifts positions
// and box bounds (a silo writes its floor top at z = 0); with
// `frozenType2` the frozen particles (Particles::frozen) get atom type 2 and
// the file declares two types; with `velocities` a Velocities section
// (vx vy vz wx wy wz, LAMMPS's order for atom_style sphere) follows.
struct LammpsDataLayout {
    Vec3 origin{0, 0, 0};
    bool frozenType2 = false;
    bool velocities = false;
};

// Written atomically (a temporary file renamed), 17 significant digits: a
// state read back with readLammpsData is bit-identical.
void writeLammpsData(const std::string& path, const Particles& particles, const LeesEdwardsBox& box,
                     double density, const LammpsDataLayout& layout = {});

// The atoms of a data file in the order of the file's Atoms section.
struct LammpsData {
    Vec3 low{0, 0, 0}, high{0, 0, 0};   // xlo ylo zlo, xhi yhi zhi
    std::vector<long> id;
    std::vector<int> type;
    std::vector<double> diameter, density;
    std::vector<Vec3> position;
    std::vector<Vec3> velocity, omega;  // zero when the file has no Velocities section
    bool hasVelocities = false;
};

// Reads atom_style sphere files (Atoms lines "id type diameter density x y z
// [ix iy iz]"; image flags are ignored: positions must lie in the box).
// Throws std::runtime_error naming the file, the line and what is wrong
// (missing header counts or sections, a tilted box, a malformed or
// duplicate atom, a Velocities line for an unknown atom).
LammpsData readLammpsData(const std::string& path);

} // namespace dem
