#include "lammpsData.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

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
        out << "LAMMPS data file written by the dem library (granularShear, granularChute, granularSilo)\n\n"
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
        if (layout.velocities) {
            out << "\nVelocities\n\n";
            for (std::size_t i = 0; i < particles.size(); ++i) {
                const Vec3 v = particles.velocity[i], w = particles.omega[i];
                out << particles.id[i] + 1 << ' ' << v.x << ' ' << v.y << ' ' << v.z << ' ' << w.x << ' ' << w.y
                    << ' ' << w.z << '\n';
            }
        }
        if (!out) throw std::runtime_error("error writing " + tmp);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
        throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

namespace {

struct LineReader {
    std::ifstream in;
    std::string path;
    long number = 0;

    bool next(std::string& line)
    {
        if (!std::getline(in, line)) return false;
        ++number;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        return true;
    }

    [[noreturn]] void fail(const std::string& what) const
    {
        throw std::runtime_error(path + ", line " + std::to_string(number) + ": " + what);
    }
};

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

std::string firstWord(const std::string& line)
{
    std::istringstream s(line);
    std::string w;
    s >> w;
    return w;
}

} // namespace

LammpsData readLammpsData(const std::string& path)
{
    LineReader r{std::ifstream(path), path};
    if (!r.in) throw std::runtime_error("cannot read " + path);
    LammpsData d;
    std::string line;
    r.next(line); // the title line
    long atoms = -1;
    bool lx = false, ly = false, lz = false;
    std::string section;
    // Header: counts and box until the first section keyword.
    while (r.next(line)) {
        if (blank(line)) continue;
        std::istringstream s(line);
        const std::string word = firstWord(line);
        if (word == "Atoms" || word == "Velocities" || word == "Masses") {
            section = word;
            break;
        }
        double a = 0, b = 0, c = 0;
        if (line.find("xy xz yz") != std::string::npos) {
            s >> a >> b >> c;
            if (a != 0 || b != 0 || c != 0) r.fail("a tilted box (xy xz yz not 0) is not supported");
        } else if (line.find("xlo xhi") != std::string::npos) {
            s >> d.low.x >> d.high.x;
            lx = true;
        } else if (line.find("ylo yhi") != std::string::npos) {
            s >> d.low.y >> d.high.y;
            ly = true;
        } else if (line.find("zlo zhi") != std::string::npos) {
            s >> d.low.z >> d.high.z;
            lz = true;
        } else if (line.find(" atoms") != std::string::npos && line.find("types") == std::string::npos) {
            s >> atoms;
        }
        if (!s) r.fail("cannot read the header line '" + line + "'");
    }
    if (atoms < 0) r.fail("no 'N atoms' line in the header");
    if (!(lx && ly && lz)) r.fail("the header lacks one of the xlo xhi, ylo yhi, zlo zhi lines");
    std::unordered_map<long, std::size_t> index;
    bool haveAtoms = false;
    while (!section.empty()) {
        std::string nextSection;
        if (section == "Atoms") haveAtoms = true;
        if (section == "Velocities" && !haveAtoms) r.fail("the Velocities section comes before the Atoms section");
        long read = 0;
        const long expected = section == "Masses" ? -1 : atoms;
        while (r.next(line)) {
            if (blank(line)) {
                if (read > 0 && (expected < 0 || read == expected)) break;
                continue;
            }
            const std::string word = firstWord(line);
            if (!std::isdigit(static_cast<unsigned char>(word[0])) && word[0] != '-') {
                nextSection = word;
                break;
            }
            std::istringstream s(line);
            if (section == "Atoms") {
                long id = 0;
                int type = 0;
                double dia = 0, rho = 0;
                Vec3 x;
                s >> id >> type >> dia >> rho >> x.x >> x.y >> x.z;
                if (!s) r.fail("an Atoms line must read 'id type diameter density x y z' (atom_style sphere)");
                if (!index.emplace(id, d.id.size()).second) r.fail("atom " + std::to_string(id) + " appears twice");
                d.id.push_back(id);
                d.type.push_back(type);
                d.diameter.push_back(dia);
                d.density.push_back(rho);
                d.position.push_back(x);
                d.velocity.push_back(Vec3{0, 0, 0}); // until a Velocities section says otherwise
                d.omega.push_back(Vec3{0, 0, 0});
            } else if (section == "Velocities") {
                long id = 0;
                Vec3 v, w;
                s >> id >> v.x >> v.y >> v.z >> w.x >> w.y >> w.z;
                if (!s) r.fail("a Velocities line must read 'id vx vy vz wx wy wz' (atom_style sphere)");
                const auto it = index.find(id);
                if (it == index.end()) r.fail("Velocities for atom " + std::to_string(id) + ", not in Atoms");
                d.velocity[it->second] = v;
                d.omega[it->second] = w;
            }
            ++read;
        }
        if (section == "Atoms" && read != atoms)
            r.fail("the Atoms section has " + std::to_string(read) + " lines, the header says " +
                   std::to_string(atoms) + " atoms");
        if (section == "Velocities") {
            if (read != atoms)
                r.fail("the Velocities section has " + std::to_string(read) + " lines, the header says " +
                       std::to_string(atoms) + " atoms");
            d.hasVelocities = true;
        }
        section = nextSection;
        while (section.empty() && r.next(line)) {
            if (!blank(line)) section = firstWord(line);
        }
    }
    if (!haveAtoms) r.fail("no Atoms section");
    return d;
}

} // namespace dem
