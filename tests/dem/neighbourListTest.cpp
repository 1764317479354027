// Cell-list neighbour search and the hand-over of contact history.
#include "neighbourList.hpp"
#include "packing.hpp"
#include "testSystems.hpp"

#include <gtest/gtest.h>

#include <set>
#include <utility>

using namespace dem;

namespace {

using IdPair = std::pair<std::uint32_t, std::uint32_t>;

std::set<IdPair> listedPairs(const Particles& p, const NeighbourList& list)
{
    std::set<IdPair> pairs;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::uint32_t k = list.start[i]; k < list.start[i + 1]; ++k) {
            const std::uint32_t a = p.id[i], b = p.id[list.partner[k]];
            pairs.insert({std::min(a, b), std::max(a, b)});
        }
    return pairs;
}

// The list holds every pair within the cutoff (1.3, minimum image) once and no other.
void expectExactlyThePairsWithinCutoff(const Particles& p, const NeighbourList& list, const LeesEdwardsBox& box)
{
    std::set<IdPair> expected;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            int image;
            if (norm2(separation(box, p.position[i], p.position[j], image)) < 1.3 * 1.3)
                expected.insert({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])});
        }
    EXPECT_EQ(listedPairs(p, list), expected);
    EXPECT_EQ(list.partner.size(), expected.size()) << "no duplicates";
}

// An antisymmetric marker H(a, b) = -H(b, a), like the spring u_ij.
Vec3 marker(std::uint32_t a, std::uint32_t b)
{
    const double s = (static_cast<double>(a) - static_cast<double>(b)) * 1e-3;
    return {s, 2 * s, 3 * s};
}

Particles randomParticles(std::size_t n, double L, std::uint64_t seed)
{
    Particles p;
    p.setMaterial(1.0, 1.0);
    p.resize(n);
    Random rng(seed);
    for (Vec3& r : p.position) r = {rng.uniform() * L, rng.uniform() * L, rng.uniform() * L};
    return p;
}

// n random particles in a cubic box of side L with the given Lees-Edwards
// offset, listed with skin 0.3.
struct ListedBox {
    Particles p;
    LeesEdwardsBox box;
    NeighbourList list;
};

ListedBox listedRandomBox(std::size_t n, double L, std::uint64_t seed, double offset, double shearRate = 0.0)
{
    ListedBox b{randomParticles(n, L, seed), LeesEdwardsBox{}, NeighbourList{}};
    b.box.length = {L, L, L};
    b.box.shearRate = shearRate;
    b.box.offset = offset;
    setSkin(b.list, 1.0, 0.3);
    rebuildNeighbourList(b.p, b.list, b.box);
    return b;
}

} // namespace

TEST(NeighbourList, CellSearchFindsExactlyThePairsWithinCutoff)
{
    for (double offset : {0.0, 2.7, 8.95}) {
        auto [p, box, list] = listedRandomBox(700, 9.0, 11, offset, 0.01);
        ASSERT_TRUE(list.usedCells);
        SCOPED_TRACE("offset " + std::to_string(offset));
        expectExactlyThePairsWithinCutoff(p, list, box);
    }
}

TEST(NeighbourList, ThreeCellsAcrossXOrYFindExactlyThePairsWithinCutoff)
{
    // A thin slab (a silo of depth 4 d: three cells across y) and a box
    // three cells across x with a Lees-Edwards offset (four x cells are
    // scanned across the z face, one of them twice through two images).
    struct Case {
        Vec3 length;
        double offset;
    };
    for (const Case c : {Case{{12.0, 4.0, 9.0}, 0.0}, Case{{4.2, 9.0, 9.0}, 1.7}, Case{{4.2, 4.0, 9.0}, 3.9}}) {
        Particles p;
        p.setMaterial(1.0, 1.0);
        p.resize(static_cast<std::size_t>(c.length.x * c.length.y * c.length.z * 0.8));
        Random rng(17);
        for (Vec3& r : p.position)
            r = {rng.uniform() * c.length.x, rng.uniform() * c.length.y, rng.uniform() * c.length.z};
        LeesEdwardsBox box;
        box.length = c.length;
        box.shearRate = 0.01;
        box.offset = c.offset;
        NeighbourList list;
        setSkin(list, 1.0, 0.3);
        rebuildNeighbourList(p, list, box);
        ASSERT_TRUE(list.usedCells);
        SCOPED_TRACE(std::to_string(c.length.x) + " x " + std::to_string(c.length.y));
        expectExactlyThePairsWithinCutoff(p, list, box);
    }
}

TEST(NeighbourList, PartnerBandsHoldEveryPartnerOutsideTheRange)
{
    // A thread adds forces on the partners of its owners and another thread
    // collects them only from the bands: a partner outside them is a lost force.
    const auto [p, box, list] = listedRandomBox(700, 9.0, 5, 3.1);
    ASSERT_TRUE(list.usedCells);
    const auto n = static_cast<std::uint32_t>(p.size());
    std::size_t outside = 0, acrossTheFace = 0;
    for (std::uint32_t begin : {0u, 1u, 211u, 350u, 500u})
        for (std::uint32_t end : {1u, 212u, 351u, 420u, 699u, 700u}) {
            if (end <= begin) continue;
            const PartnerBands bands = partnerBands(list, n, begin, end);
            const auto inBand = [&](std::uint32_t j) {
                for (IndexInterval b : bands.band)
                    if (j >= b.begin && j < b.end) return true;
                return false;
            };
            for (IndexInterval b : bands.band)
                EXPECT_TRUE(b.end <= begin || b.begin >= end || b.begin == b.end) << "a band overlaps its range";
            for (std::uint32_t i = begin; i < end; ++i)
                for (std::uint32_t k = list.start[i]; k < list.start[i + 1]; ++k) {
                    const std::uint32_t j = list.partner[k];
                    if (j >= begin && j < end) continue;
                    ++outside;
                    acrossTheFace += j < begin;
                    EXPECT_TRUE(inBand(j)) << "owners [" << begin << ", " << end << "): partner " << j << " of " << i;
                }
        }
    EXPECT_GT(outside, 1000u) << "the test needs partners outside the ranges";
    EXPECT_GT(acrossTheFace, 100u) << "and pairs across the z face, listed by the upper particle";
}

TEST(NeighbourList, HistorySurvivesRebuildAndResorting)
{
    auto [p, box, list] = listedRandomBox(500, 8.0, 5, 1.7);
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::uint32_t k = list.start[i]; k < list.start[i + 1]; ++k)
            list.history[k] = marker(p.id[i], p.id[list.partner[k]]);
    const std::set<IdPair> before = listedPairs(p, list);
    // A rigid shift moves particles into other cells: the sort permutes them.
    const std::vector<std::uint32_t> idsBefore = p.id;
    for (std::size_t i = 0; i < p.size(); ++i) {
        Vec3 v{0, 0, 0};
        p.position[i] += Vec3{3.1, 2.3, 0.0};
        wrapIntoBox(box, p.position[i], v);
    }
    rebuildNeighbourList(p, list, box);
    ASSERT_NE(p.id, idsBefore) << "the test needs a permutation";
    ASSERT_EQ(listedPairs(p, list), before);
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::uint32_t k = list.start[i]; k < list.start[i + 1]; ++k) {
            const Vec3 h = list.history[k], m = marker(p.id[i], p.id[list.partner[k]]);
            ASSERT_DOUBLE_EQ(h.x, m.x);
            ASSERT_DOUBLE_EQ(h.y, m.y);
            ASSERT_DOUBLE_EQ(h.z, m.z);
        }
}

namespace {

// Runs `steps` steps and returns the shear-stress virial of each step.
std::vector<double> virialSeries(Simulation& sim, int steps, bool rebuildEveryStep)
{
    std::vector<double> out;
    for (int k = 0; k < steps; ++k) {
        if (rebuildEveryStep) requestRebuild(sim.list);
        ContactSums sums;
        step(sim, &sums);
        out.push_back(sums.virial(0, 2));
    }
    return out;
}

double maxRelativeDifference(const std::vector<double>& a, const std::vector<double>& b)
{
    double scale = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        scale = std::max(scale, std::fabs(a[k]));
        diff = std::max(diff, std::fabs(a[k] - b[k]));
    }
    return diff / scale;
}

} // namespace

TEST(NeighbourList, FrequentRebuildsDoNotChangeTheDynamics)
{
    const Simulation start = demTest::shearedPacking(250, 0.60, 0.5, 1e-2, 0.3);
    Simulation a = start, b = start;
    const std::vector<double> sa = virialSeries(a, 300, false);
    const std::vector<double> sb = virialSeries(b, 300, true);
    ASSERT_GT(b.list.builds, a.list.builds + 250);
    // Lost springs would change the frictional stress at order one.
    EXPECT_LT(maxRelativeDifference(sa, sb), 1e-6);
}

TEST(NeighbourList, HistoryCarriedAcrossLeesEdwardsFaces)
{
    // Shifting everything up by dz (and the velocities by gamma_dot dz, the
    // streaming difference) is an exact symmetry of Lees-Edwards shear, but
    // it changes which contacts straddle the z faces and when they cross.
    const Simulation start = demTest::shearedPacking(250, 0.60, 0.5, 1e-2, 0.3);
    Simulation a = start, b = start;
    const double dz = 0.37 * b.box.length.z;
    for (std::size_t i = 0; i < b.particles.size(); ++i) {
        b.particles.position[i].z += dz;
        b.particles.velocity[i].x += b.box.shearRate * dz;
        wrapIntoBox(b.box, b.particles.position[i], b.particles.velocity[i]);
    }
    requestRebuild(b.list); // history handed over at the rebuild
    const std::vector<double> sa = virialSeries(a, 400, false);
    const std::vector<double> sb = virialSeries(b, 400, false);
    EXPECT_LT(maxRelativeDifference(sa, sb), 1e-6);
}
