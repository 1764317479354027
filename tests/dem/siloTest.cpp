// The silo mode: geometry of the orifice, frozen walls and floor, the
// opening, re-insertion, free fall through the orifice and the mass rate,
// against hand calculations.
#include "siloRun.hpp"
#include "testSystems.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace dem;

namespace {

constexpr double pi = 3.14159265358979323846;

// A small, soft silo (K = 2000 m g/d: dt ~ 1e-3 sqrt(d/g)).
SiloSettings smallSilo()
{
    SiloSettings s;
    s.width = 12.0;
    s.depth = 4.0;
    s.fill = 10.0;
    s.orifice = 6.0;
    s.stiffness = 2000.0;
    s.settleTime = 8.0;
    s.time = 10.0;
    s.transient = 2.0;
    s.blocks = 4;
    s.reinsertEvery = 100; // 0.1 sqrt(d/g), as 1000 steps at K = 2e5
    return s;
}

// Walls and floor (no plug) and the given mobile spheres, at rest, opened.
Simulation emptySilo(const SiloSettings& s, SiloGeometry& g, const std::vector<Vec3>& mobile)
{
    g = siloGeometry(s);
    Simulation sim = gravitySimulation(s);
    sim.box.length = {s.width + 3.0, s.depth, siloBoxHeight(s, g)};
    std::vector<Vec3> frozen = siloFrozen(s, g);
    frozen.resize(g.walls + g.floor);
    g.plug = 0;
    sim.particles.resize(frozen.size() + mobile.size());
    sim.particles.frozen = static_cast<std::uint32_t>(frozen.size());
    std::copy(frozen.begin(), frozen.end(), sim.particles.position.begin());
    std::copy(mobile.begin(), mobile.end(), sim.particles.position.begin() + static_cast<std::ptrdiff_t>(frozen.size()));
    sim.gravity = {0.0, 0.0, -chuteUnits(s.stiffness).g};
    setThreads(sim, 1);
    refreshForces(sim);
    return sim;
}

double nearestOther(const Simulation& sim, std::size_t i)
{
    double best = 1e300;
    const Vec3 L = sim.box.length;
    for (std::size_t j = 0; j < sim.particles.size(); ++j) {
        if (j == i) continue;
        const Vec3 a = sim.particles.position[i], b = sim.particles.position[j];
        const double dx = wrapPeriodic(a.x - b.x, L.x), dy = wrapPeriodic(a.y - b.y, L.y),
                     dz = wrapPeriodic(a.z - b.z, L.z);
        best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    return best;
}

} // namespace

TEST(Silo, NoFloorSphereWithinTheOrificeGap)
{
    for (double D : {3.0, 6.0, 7.3, 16.0}) {
        SiloSettings s = smallSilo();
        s.width = 30.0;
        s.orifice = D;
        SiloGeometry g = siloGeometry(s);
        const std::vector<Vec3> frozen = siloFrozen(s, g);
        ASSERT_EQ(frozen.size(), g.walls + g.floor + g.plug);
        ASSERT_GT(g.plug, 0u);
        // Clear gap: the nearest floor sphere surface is D/2 from the centre
        // plane (the edge rows), none closer.
        double nearest = 1e300;
        for (std::size_t i = g.walls; i < g.walls + g.floor; ++i) {
            const double surface = std::fabs(frozen[i].x - g.centre) - 0.5;
            nearest = std::min(nearest, surface);
            EXPECT_GE(surface, 0.5 * D - 1e-12) << "floor sphere " << i << " at x = " << frozen[i].x - g.centre;
            // Floor centres within the inner width (to the wall layers' planes), at the floor.
            EXPECT_GE(frozen[i].x, g.innerLeft - 0.5 - 1e-12);
            EXPECT_LE(frozen[i].x, g.innerRight + 0.5 + 1e-12);
            EXPECT_LT(frozen[i].z, g.floorTop - 0.4 + 1e-12);
            EXPECT_GT(frozen[i].z, g.floorTop - 1.4 - 1e-12);
        }
        EXPECT_NEAR(nearest, 0.5 * D, 1e-12);
        // The plug is in the gap.
        for (std::size_t i = g.walls + g.floor; i < frozen.size(); ++i)
            EXPECT_LT(std::fabs(frozen[i].x - g.centre), 0.5 * D + 0.5);
        // Mean top of the floor's upper layer (centres above -0.9) at z = 0 within the jitter's spread.
        double top = 0.0, count = 0.0;
        for (std::size_t i = g.walls; i < g.walls + g.floor; ++i)
            if (frozen[i].z > g.floorTop - 0.9) {
                top += frozen[i].z + 0.5 - g.floorTop;
                ++count;
            }
        EXPECT_NEAR(top / count, 0.0, 0.02);
        // Walls: the inner layers' mean surfaces are W apart.
        double left = 0.0, right = 0.0, nl = 0.0, nr = 0.0;
        for (std::size_t i = 0; i < g.walls; ++i) {
            if (std::fabs(frozen[i].x - (g.innerLeft - 0.5)) <= 0.1 + 1e-12) {
                left += frozen[i].x + 0.5;
                ++nl;
            } else if (std::fabs(frozen[i].x - (g.innerRight + 0.5)) <= 0.1 + 1e-12) {
                right += frozen[i].x - 0.5;
                ++nr;
            }
        }
        EXPECT_NEAR(right / nr - left / nl, s.width, 0.02);
        EXPECT_GT(g.wallRoughness, 0.3);
        EXPECT_GT(g.floorRoughness, 0.3);
    }
}

TEST(Silo, WallsAndFloorNeverMoveMobileCountConservedNoneLeaksThrough)
{
    const SiloSettings s = smallSilo();
    SiloGeometry g;
    Simulation sim = prepareSilo(s, g);
    const std::size_t mobile = siloMobileParticles(s);
    ASSERT_EQ(sim.particles.size() - sim.particles.frozen, mobile);
    const SettleResult settle = settleSilo(sim, s, g);
    EXPECT_GT(settle.time, 0.0);
    // Closed: nothing below the floor.
    for (std::size_t i = 0; i < sim.particles.size(); ++i)
        if (!sim.particles.isFrozen(i)) {
            ASSERT_GT(sim.particles.position[i].z, g.floorTop - 0.5);
        }
    const std::size_t plug = g.plug;
    openOrifice(sim, g);
    EXPECT_EQ(g.plug, 0u);
    EXPECT_EQ(sim.particles.size(), g.walls + g.floor + mobile) << plug << " plug spheres deleted";
    std::map<std::uint32_t, Vec3> start;
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        EXPECT_LT(sim.particles.id[i], sim.particles.size()) << "ids renumbered";
        EXPECT_EQ(norm2(sim.particles.velocity[i]), 0.0);
        if (sim.particles.isFrozen(i)) start[sim.particles.id[i]] = sim.particles.position[i];
    }
    Random rng(3);
    std::size_t samples = 0;
    SiloObserver observer;
    observer.onSample = [&](const SiloSample& x) {
        ++samples;
        ASSERT_EQ(x.mobile, mobile);
        for (std::size_t i = 0; i < sim.particles.size(); ++i) {
            const Vec3 r = sim.particles.position[i];
            if (sim.particles.isFrozen(i)) {
                const Vec3 r0 = start.at(sim.particles.id[i]);
                ASSERT_EQ(r.x, r0.x);
                ASSERT_EQ(r.y, r0.y);
                ASSERT_EQ(r.z, r0.z);
                ASSERT_EQ(norm2(sim.particles.velocity[i]), 0.0);
                ASSERT_EQ(norm2(sim.particles.omega[i]), 0.0);
                continue;
            }
            // Inside the walls, and into the floor only through the orifice
            // (below it the jet spreads).
            ASSERT_GT(r.x, g.innerLeft - 0.45) << sim.particles.id[i];
            ASSERT_LT(r.x, g.innerRight + 0.45) << sim.particles.id[i];
            if (r.z < g.floorTop - 0.9 && r.z > g.floorTop - 1.9) {
                ASSERT_LT(std::fabs(r.x - g.centre), 0.5 * s.orifice) << sim.particles.id[i];
            }
        }
    };
    const SiloResult run = runSilo(sim, s, g, rng, observer);
    ASSERT_TRUE(run.complete) << run.failure;
    EXPECT_EQ(samples, run.samples.size());
    EXPECT_GT(run.samples.back().removed, 20u) << "nothing flowed: the test proves nothing";
    const SiloSummary sum = summarizeSilo(run, s, g, sim);
    EXPECT_GT(sum.rate.mean, 0.0);
    // Just above a 6 d orifice in a 10 d fill the bulk window is dilated by the flow.
    EXPECT_GT(sum.phiBulk, 0.35);
    EXPECT_LT(sum.phiBulk, 0.66);
    // Spheres leave downward through the orifice: v_z < 0 in the central bins of the orifice plane.
    const std::size_t mid = run.bins.count / 2;
    EXPECT_LT(sum.vz[mid], 0.0);
    EXPECT_GT(sum.phi[mid], 0.1);
}

TEST(Silo, ReinsertedSphereIsInTheSlabAtRestAndClearOfAllOthers)
{
    const SiloSettings s = smallSilo();
    SiloGeometry g;
    Simulation sim = prepareSilo(s, g);
    advance(sim, 2000);
    openOrifice(sim, g);
    // Drop one mobile sphere below the drain, moving and spinning.
    std::size_t i = 0;
    while (sim.particles.isFrozen(i)) ++i;
    const std::uint32_t id = sim.particles.id[i];
    sim.particles.position[i] = {g.centre, 1.0, g.drain - 0.2};
    sim.particles.velocity[i] = {0.1, 0.0, -3.0};
    sim.particles.omega[i] = {1.0, 2.0, 3.0};
    refreshForces(sim);
    Random rng(9);
    std::size_t failed = 7;
    ASSERT_EQ(reinsertDrained(sim, g, rng, &failed), 1u);
    EXPECT_EQ(failed, 0u);
    const std::size_t k = demTest::indexOf(sim, id);
    const Vec3 r = sim.particles.position[k];
    EXPECT_GE(r.x, g.insertLeft);
    EXPECT_LE(r.x, g.insertRight);
    EXPECT_GE(r.x - g.innerLeft, 0.5);
    EXPECT_GE(g.innerRight - r.x, 0.5);
    EXPECT_GE(r.z, g.floorTop + s.fill + 2.0);
    EXPECT_LE(r.z, g.floorTop + s.fill + 2.0 + s.insertHeight);
    EXPECT_EQ(norm2(sim.particles.velocity[k]), 0.0);
    EXPECT_EQ(norm2(sim.particles.omega[k]), 0.0);
    EXPECT_GE(nearestOther(sim, k), 1.0);
    // No spring of its pairs survives.
    for (std::size_t a = 0; a + 1 < sim.list.start.size(); ++a)
        for (std::uint32_t p = sim.list.start[a]; p < sim.list.start[a + 1]; ++p)
            if (a == k || sim.list.partner[p] == k) {
                EXPECT_EQ(norm2(sim.list.history[p]), 0.0);
            }
    // Nothing else is below the drain: a second call moves nothing.
    EXPECT_EQ(reinsertDrained(sim, g, rng), 0u);

    // Where every try fails (an insertion "slab" on a wall layer's plane,
    // within 1 d of a wall sphere everywhere) the sphere stays for later.
    sim.particles.position[k] = {g.centre, 1.0, g.drain - 0.2};
    refreshForces(sim);
    SiloGeometry blocked = g;
    blocked.insertLeft = blocked.insertRight = g.innerLeft - 0.5;
    ASSERT_EQ(reinsertDrained(sim, blocked, rng, &failed), 0u);
    EXPECT_EQ(failed, 1u);
    EXPECT_EQ(sim.particles.position[demTest::indexOf(sim, id)].z, g.drain - 0.2);
}

TEST(Silo, SingleSphereFallsFreelyThroughTheOrificeAndIsReinsertedOnce)
{
    SiloSettings s = smallSilo();
    s.orifice = 8.0;
    s.time = 6.0;
    s.transient = 0.0;
    s.blocks = 2;
    SiloGeometry g = siloGeometry(s);
    const Vec3 z0{g.centre, 2.0, g.floorTop + 2.0};
    Simulation sim = emptySilo(s, g, {z0});
    const double gz = -sim.gravity.z;
    const ChuteUnits units = chuteUnits(s.stiffness);
    // Free fall: velocity Verlet is exact for a constant force.
    for (int k = 1; k <= 40; ++k) {
        advance(sim, 100);
        const double t = sim.time;
        const std::size_t i = demTest::indexOf(sim, sim.particles.frozen);
        EXPECT_NEAR(sim.particles.position[i].z, z0.z - 0.5 * gz * t * t, 1e-10) << "t = " << t;
        EXPECT_EQ(sim.particles.position[i].x, z0.x);
        EXPECT_EQ(sim.particles.position[i].y, z0.y);
    }
    // The whole run: it crosses z = -fall once at t_d = sqrt(2 (2 + fall)),
    // is re-inserted at the end of that interval and cannot reach the
    // drain again before the end (>= 14 d to fall from the slab, 7 > 6 - t_d).
    sim = emptySilo(s, g, {z0});
    Random rng(1);
    const SiloResult run = runSilo(sim, s, g, rng, {});
    ASSERT_TRUE(run.complete) << run.failure;
    const double td = std::sqrt(2.0 * (2.0 + s.fall));
    const double interval = s.reinsertEvery * sim.dt / units.time;
    std::size_t when = 0;
    for (std::size_t k = 0; k < run.samples.size(); ++k)
        if (run.samples[k].removed == 1 && (k == 0 || run.samples[k - 1].removed == 0)) when = k;
    EXPECT_EQ(run.samples.back().removed, 1u);
    EXPECT_GE(run.samples[when].time, td);
    EXPECT_LT(run.samples[when].time - interval, td);
    // Hand count: one sphere of mass m over the whole run (transient 0):
    // W = m / (T Ly) with T the intervals' total length.
    const SiloSummary sum = summarizeSilo(run, s, g, sim);
    const double T = static_cast<double>(run.samples.size()) * interval;
    EXPECT_NEAR(sum.rate.mean, 1.0 / (T * s.depth), 1e-12);
    EXPECT_EQ(sum.removed, 1u);
    // Re-inserted in the slab at rest, then fallen freely for what was left.
    const std::size_t i = demTest::indexOf(sim, sim.particles.frozen);
    const double left = s.time - run.samples[when].time;
    EXPECT_GT(sim.particles.position[i].z, g.floorTop + s.fill + 2.0 - 0.5 * left * left - 1e-9);
    EXPECT_LT(sim.particles.position[i].z, g.floorTop + s.fill + 2.0 + s.insertHeight);
}

TEST(Silo, RateAndSteadinessFromHandCountedSeries)
{
    SiloSettings s = smallSilo();
    s.blocks = 4;
    s.transient = 1.0;
    SiloGeometry g = siloGeometry(s);
    const Simulation sim = gravitySimulation(s);
    const ChuteUnits units = chuteUnits(s.stiffness);
    const double interval = s.reinsertEvery * sim.dt / units.time;
    const auto series = [&](const std::vector<int>& counts) {
        SiloResult run;
        std::uint64_t total = 0;
        for (std::size_t k = 0; k < counts.size(); ++k) {
            SiloSample x;
            x.time = static_cast<double>(k + 1) * interval;
            total += static_cast<std::uint64_t>(counts[k]);
            x.removed = total;
            x.rate = counts[k] / (interval * s.depth);
            run.samples.push_back(x);
        }
        return summarizeSilo(run, s, g, sim);
    };
    // 40 intervals; those starting before t = 1 are the transient.
    const std::size_t skip = static_cast<std::size_t>(std::ceil(1.0 / interval - 1e-9));
    const std::size_t n = 40 - skip, half = n / 2;
    std::vector<int> steady(40), ramp(40);
    double steadySum = 0.0, rampSum = 0.0;
    for (std::size_t k = 0; k < 40; ++k) {
        steady[k] = k < skip ? 50 : (k % 2 ? 2 : 4);
        ramp[k] = k < skip ? 0 : (k < skip + half ? 2 : 6);
        if (k >= skip) {
            steadySum += steady[k];
            rampSum += ramp[k];
        }
    }
    const double unit = 1.0 / (interval * s.depth); // m per interval per unit depth
    const SiloSummary a = series(steady);
    EXPECT_EQ(a.intervals, n);
    EXPECT_NEAR(a.from, static_cast<double>(skip) * interval, 1e-12);
    EXPECT_NEAR(a.rate.mean, steadySum / n * unit, 1e-9);
    EXPECT_EQ(a.removed, static_cast<std::uint64_t>(steadySum));
    EXPECT_TRUE(a.steady);
    const SiloSummary b = series(ramp);
    EXPECT_NEAR(b.rate.mean, rampSum / n * unit, 1e-9);
    EXPECT_NEAR(b.firstHalf.mean, 2.0 * unit, 1e-9);
    EXPECT_NEAR(b.secondHalf.mean, 6.0 * unit, 1e-9);
    EXPECT_FALSE(b.steady);
}

TEST(Silo, BadSettingsNameOptionAndRange)
{
    const auto rejected = [](void (*spoil)(SiloSettings&), const std::string& option, const std::string& range) {
        SiloSettings s;
        spoil(s);
        demTest::expectRejected(s, option, range);
    };
    EXPECT_NO_THROW(validate(SiloSettings{}));
    rejected([](SiloSettings& s) { s.orifice = 2.0; }, "orifice", "> 2 d and < width - 4 d");
    rejected([](SiloSettings& s) { s.orifice = 46.0; }, "orifice", "< width - 4 d = 46");
    rejected([](SiloSettings& s) { s.depth = 3.0; }, "depth", "[3 (d + skin), 1e3]");
    rejected([](SiloSettings& s) { s.width = 8.0; }, "width", "[10, 1e4]");
    rejected([](SiloSettings& s) { s.fill = 1.0; }, "fill", "[5, 1e4]");
    rejected([](SiloSettings& s) { s.fall = 1.0; }, "fall", "[2, 1e3]");
    rejected([](SiloSettings& s) { s.transient = s.time; }, "transient", "[0, time)");
    rejected([](SiloSettings& s) { s.blocks = 5; }, "blocks", "even and >= 2");
    rejected([](SiloSettings& s) { s.reinsertEvery = 0; }, "reinsert-every", "[1, 1e6]");
    rejected([](SiloSettings& s) { s.mu = -1.0; }, "mu", ">= 0");
    // N = round(0.6 W Ly H / (pi/6)).
    EXPECT_EQ(siloMobileParticles(SiloSettings{}), static_cast<std::size_t>(std::llround(0.6 * 50 * 4 * 50 / (pi / 6))));
}

TEST(Silo, SphereAtTheBottomFaceStopsTheRun)
{
    SiloSettings s = smallSilo();
    SiloGeometry g = siloGeometry(s);
    Simulation sim = emptySilo(s, g, {{g.centre, 1.0, 1.0}});
    try {
        checkSiloFaces(sim, g);
        ADD_FAILURE() << "not detected";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("mobile particle " + std::to_string(sim.particles.frozen)), std::string::npos)
            << e.what();
    }
}
