#include "lammpsData.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace dem {

void writeLammpsData(const std::string& path, const Particles& particles, const LeesEdwardsBox& box,
                     double density, const LammpsDataLayout& layout)
{
    const std::string tmp = path + ".tmp";
    const Vec3 o = layout.origin;
    {
        std::ofstream out(tmp);
        if (!out) throw std::runtime_error("cannot write " + tmp);
        out.precision(17);
        out << "LAMMPS data file written by granularShear\n\n"
            << particles.size() << " atoms\n" << (layout.frozenType2 ? 2 : 1) << " atom types\n\n"
            << o.x << ' ' << o.x + box.length.x << " xlo xhi\n"
            << o.y << ' ' << o.y + box.length.y << " ylo yhi\n"
            << o.z << ' ' << o.z + box.length.z << " zlo zhi\n"
            << "0 0 0 xy xz yz\n\nAtoms # sphere\n\n";
        for (std::size_t i = 0; i < particles.size(); ++i) {
            const Vec3 r = particles.position[i] + o;
            const int type = layout.frozenType2 && particles.isFrozen(i) ? 2 : 1;
            out << particles.id[i] + 1 << ' ' << type << ' ' << particles.diameter << ' ' << density << ' '
                << r.x << ' ' << r.y << ' ' << r.z << '\n';
        }
        if (!out) throw std::runtime_error("error writing " + tmp);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
        throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

} // namespace dem
