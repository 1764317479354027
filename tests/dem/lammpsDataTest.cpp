// LAMMPS data files: what is written reads back bit for bit, and bad files
// are rejected naming the line and the problem.
#include "chuteRun.hpp"
#include "lammpsData.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>

using namespace dem;

namespace {

std::string tempPath(const std::string& name)
{
    return ::testing::TempDir() + "lammpsDataTest-" + name;
}

void writeText(const std::string& path, const std::string& text)
{
    std::ofstream(path) << text;
}

std::string errorOf(const std::string& path)
{
    try {
        readLammpsData(path);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "no error";
}

const char* header = "title\n\n2 atoms\n1 atom types\n\n0 4 xlo xhi\n0 4 ylo yhi\n0 8 zlo zhi\n\n";

} // namespace

TEST(LammpsData, WrittenStateReadsBackBitForBit)
{
    ChuteSettings s;
    s.height = 3.0;
    s.length = 5.0;
    s.width = 5.0;
    s.stiffness = 2000.0;
    s.base = ChuteBase::monolayer;
    Simulation sim = prepareChute(s);
    advance(sim, 3000); // landed and flowing: velocities and spins non-zero
    const std::string path = tempPath("roundTrip.data");
    writeLammpsData(path, sim.particles, sim.box, 1.0, {Vec3{0, 0, 0}, true, true});
    const LammpsData d = readLammpsData(path);
    ASSERT_EQ(d.id.size(), sim.particles.size());
    EXPECT_TRUE(d.hasVelocities);
    EXPECT_EQ(d.high.x, sim.box.length.x);
    EXPECT_EQ(d.high.z, sim.box.length.z);
    std::map<long, std::size_t> row;
    for (std::size_t k = 0; k < d.id.size(); ++k) row[d.id[k]] = k;
    int spinning = 0;
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        const std::size_t k = row.at(static_cast<long>(sim.particles.id[i]) + 1);
        EXPECT_EQ(d.type[k], sim.particles.isFrozen(i) ? 2 : 1);
        EXPECT_EQ(d.position[k].x, sim.particles.position[i].x);
        EXPECT_EQ(d.position[k].z, sim.particles.position[i].z);
        EXPECT_EQ(d.velocity[k].x, sim.particles.velocity[i].x);
        EXPECT_EQ(d.velocity[k].z, sim.particles.velocity[i].z);
        EXPECT_EQ(d.omega[k].y, sim.particles.omega[i].y);
        spinning += sim.particles.omega[i].y != 0.0;
    }
    EXPECT_GT(spinning, 10);
    std::remove(path.c_str());
}

TEST(LammpsData, BadFilesNameTheLineAndTheProblem)
{
    const std::string path = tempPath("bad.data");
    writeText(path, std::string(header) + "Atoms # sphere\n\n1 1 1 1 0.5 0.5 0.5\n2 1 1 1 0.5\n");
    EXPECT_NE(errorOf(path).find("line 13: an Atoms line must read 'id type diameter density x y z'"),
              std::string::npos) << errorOf(path);
    writeText(path, std::string(header) + "Atoms # sphere\n\n1 1 1 1 0.5 0.5 0.5\n1 1 1 1 2.5 0.5 0.5\n");
    EXPECT_NE(errorOf(path).find("atom 1 appears twice"), std::string::npos) << errorOf(path);
    writeText(path, std::string(header) + "Atoms # sphere\n\n1 1 1 1 0.5 0.5 0.5\n\n");
    EXPECT_NE(errorOf(path).find("the Atoms section has 1 lines, the header says 2 atoms"), std::string::npos)
        << errorOf(path);
    writeText(path, std::string(header) + "Atoms # sphere\n\n1 1 1 1 0.5 0.5 0.5\n2 1 1 1 2.5 0.5 0.5\n\n"
                                          "Velocities\n\n1 0 0 0 0 0 0\n3 0 0 0 0 0 0\n");
    EXPECT_NE(errorOf(path).find("Velocities for atom 3, not in Atoms"), std::string::npos) << errorOf(path);
    writeText(path, "title\n\n2 atoms\n\n0 4 xlo xhi\n0 4 ylo yhi\n\nAtoms\n\n");
    EXPECT_NE(errorOf(path).find("lacks one of the xlo xhi, ylo yhi, zlo zhi lines"), std::string::npos)
        << errorOf(path);
    writeText(path, "title\n\n2 atoms\n\n0 4 xlo xhi\n0 4 ylo yhi\n0 4 zlo zhi\n1 0 0 xy xz yz\n\nAtoms\n\n");
    EXPECT_NE(errorOf(path).find("a tilted box"), std::string::npos) << errorOf(path);
    EXPECT_NE(errorOf(tempPath("missing.data")).find("cannot read"), std::string::npos);
    std::remove(path.c_str());
}

TEST(LammpsData, ChuteFromDataNeedsABaseAndTheEnginesUnits)
{
    const std::string path = tempPath("chute.data");
    ChuteSettings s;
    const auto error = [&]() -> std::string {
        try {
            chuteFromData(s, path);
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "no error";
    };
    writeText(path, std::string(header) + "Atoms # sphere\n\n1 1 1 1 0.5 0.5 0.5\n2 1 1 1 2.5 0.5 2.5\n");
    EXPECT_NE(error().find("no atoms of type 2"), std::string::npos) << error();
    writeText(path, std::string(header) + "Atoms # sphere\n\n1 2 1 1 0.5 0.5 0.5\n2 1 2 1 2.5 0.5 2.5\n");
    EXPECT_NE(error().find("atom 2 has diameter 2"), std::string::npos) << error();
    writeText(path, std::string(header) + "Atoms # sphere\n\n1 2 1 1 0.5 0.5 0.5\n2 3 1 1 2.5 0.5 2.5\n");
    EXPECT_NE(error().find("atom 2 has type 3"), std::string::npos) << error();
    writeText(path, std::string(header) + "Atoms # sphere\n\n1 2 1 1 0.5 0.5 0.5\n2 1 1 1 2.5 0.5 9.5\n");
    EXPECT_NE(error().find("atom 2 lies outside the box in z"), std::string::npos) << error();
    std::remove(path.c_str());
}
