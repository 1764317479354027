// granularSilo: discharge of a quasi-2-D silo of frictional soft spheres
// through a slot in its flat floor, with the spheres that leave re-inserted
// at the top (the gravity-driven mode of the dem library, as granularChute).
// A thin shell: options, progress, output files.
#include "gitVersion.hpp"
#include "gravityTool.hpp"
#include "lammpsData.hpp"
#include "outputFiles.hpp"
#include "progress.hpp"
#include "siloRun.hpp"
#include "toolCommon.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <sstream>
#include <string>

namespace {

using granularShear::Clock;
using granularShear::Progress;
using granularShear::secondsSince;
using granularShear::statistic;
using granularShear::stopRequested;


std::string profilesCsv(const dem::SiloSummary& sum, const dem::SiloBins& bins, const dem::SiloGeometry& g)
{
    std::ostringstream out;
    out.precision(10);
    out << "x,phi,phi_stderr,vz,vz_stderr\n";
    for (std::size_t k = 0; k < bins.count; ++k)
        out << bins.centre(k) - g.centre << ',' << sum.phi[k] << ',' << sum.phiError[k] << ',' << sum.vz[k] << ','
            << sum.vzError[k] << '\n';
    return out.str();
}

} // namespace

int main(int argc, char** argv)
{
    dem::SiloSettings s;
    std::string contact = "hooke";
    std::string csvPath = "granularSilo.csv", profilesPath = "granularSilo-profiles.csv",
                jsonPath = "granularSilo.json", dataPath;
    bool quiet = false;

    CLI::App app{
        "granularSilo: discharge of a quasi-2-D silo (periodic depth) through a slot of clear width D in\n"
        "its rough frozen floor, spheres falling below z = -fall re-inserted at rest in a slab above the\n"
        "fill, so the fill stays; contact law of granularShear/granularChute. Units m = d = g = 1 (m the\n"
        "particle mass): lengths d, times sqrt(d/g), the mass rate per unit depth W in m g^1/2 d^-3/2.\n"
        "Frame: the orifice's centre plane at x = 0, the floor's mean top at z = 0."};
    app.add_option("--width", s.width, "clear inner width W between the walls' mean surfaces in d, [10, 1e4]")
        ->capture_default_str();
    app.add_option("--depth", s.depth, "periodic depth Ly in d, >= 3 (d + skin)")->capture_default_str();
    app.add_option("--fill", s.fill,
                   "fill height H in d: N = round(0.6 W Ly H / (pi/6)) mobile spheres, [5, 1e4]")
        ->capture_default_str();
    app.add_option("--orifice,-D", s.orifice, "clear orifice width D in d, > 2 and < width - 4")
        ->capture_default_str();
    app.add_option("--fall", s.fall, "spheres with centre below z = -fall are re-inserted, [2, 1e3] d")
        ->capture_default_str();
    granularShear::addGravityContactOptions(app, s, contact);
    app.add_option("--settle-time", s.settleTime,
                   "longest settling with the orifice closed in sqrt(d/g) (ends earlier once the kinetic "
                   "energy per sphere < 1e-6 m g d), >= 0")
        ->capture_default_str();
    app.add_option("--time", s.time, "discharge after the opening in sqrt(d/g), > 0")->capture_default_str();
    app.add_option("--reinsert-every", s.reinsertEvery, "steps between re-insertions (and samples), [1, 1e6]")
        ->capture_default_str();
    app.add_option("--insert-height", s.insertHeight,
                   "thickness h of the insertion slab [H + 2, H + 2 + h] in d, [1, 1e3]; it bounds the rate "
                   "the re-insertion sustains (about 61 (W/50) sqrt(h/4) at width W)")
        ->capture_default_str();
    app.add_option("--transient", s.transient, "averages start this long after the opening, [0, time) sqrt(d/g)")
        ->capture_default_str();
    app.add_option("--steady-tolerance", s.steadyTolerance,
                   "steady when the two halves' rates differ by <= max(this W, 3 sigma), (0, 1)")
        ->capture_default_str();
    app.add_option("--blocks", s.blocks, "blocks for the block-average standard error, even, >= 2")
        ->capture_default_str();
    app.add_option("--csv", csvPath, "time series CSV (empty: none)")->capture_default_str();
    app.add_option("--profiles", profilesPath, "orifice profiles CSV (empty: none)")->capture_default_str();
    app.add_option("--json", jsonPath, "summary JSON")->capture_default_str();
    app.add_option("--write-data", dataPath,
                   "write the state at the opening as a LAMMPS data file (silo frame, engine units d = rho_s "
                   "= 1; type 2 frozen, type 1 mobile)");
    app.add_flag("--quiet,-q", quiet, "no progress line");
    CLI11_PARSE(app, argc, argv);

    if (const int status = granularShear::checkSettings(s, contact, jsonPath)) return status;

    granularShear::stopOnSignals();
    const auto wallStart = Clock::now();
    const std::clock_t cpuStart = std::clock();
    Progress progress(!quiet);

    try {
        dem::SiloGeometry g;
        dem::Simulation sim = dem::prepareSilo(s, g);
        const dem::ChuteUnits units = dem::chuteUnits(s.stiffness, sim.particles.diameter, 1.0);
        const std::size_t plugParticles = g.plug;
        const auto settleStart = Clock::now();
        const dem::SettleResult settle = dem::settleSilo(
            sim, s, g,
            [&](double t, double energy) {
                char extra[96];
                std::snprintf(extra, sizeof extra, "t %.4g/%.4g  KE %.3g (stop < 1e-6)", t, s.settleTime, energy);
                progress.show("settle", s.settleTime > 0 ? t / s.settleTime : 1.0, extra);
            },
            &stopRequested);
        progress.done();
        const double settleSeconds = secondsSince(settleStart);
        dem::openOrifice(sim, g);
        const dem::LammpsDataLayout layout{dem::Vec3{-g.centre, 0.0, -g.floorTop}, true};
        if (!dataPath.empty()) dem::writeLammpsData(dataPath, sim.particles, sim.box, 1.0, layout);
        const double prepareSeconds = secondsSince(wallStart);

        granularShear::StreamingCsv csv(csvPath, "time,removed,rate,kinetic_energy,mobile,above_floor,failed");
        dem::SiloObserver observer;
        observer.stop = &stopRequested;
        const granularShear::RunClock runClock(sim);
        double lastRate = 0.0;
        std::uint64_t lastRemoved = 0;
        observer.onSample = [&](const dem::SiloSample& x) {
            if (csv.enabled())
                csv.row() << x.time << ',' << x.removed << ',' << x.rate << ',' << x.kineticEnergy << ',' << x.mobile
                          << ',' << x.aboveFloor << ',' << x.failed << '\n';
            lastRate = x.time > 0 ? static_cast<double>(x.removed) * sim.particles.mass / units.mass / (x.time * s.depth) : 0.0;
            lastRemoved = x.removed;
        };
        observer.onProgress = [&](double t) {
            const double rate = runClock.rate(sim);
            char extra[160];
            std::snprintf(extra, sizeof extra, "t %.4g/%.4g  removed %llu  W(0..t) %.4g  %.3g particle-steps/s", t,
                          s.time, static_cast<unsigned long long>(lastRemoved), lastRate, rate);
            progress.show("discharge", t / s.time, extra);
        };
        dem::Random reinsertion(s.seed ^ 0x7265696eULL);
        const dem::SiloResult run =
            settle.stopped ? dem::SiloResult{} : dem::runSilo(sim, s, g, reinsertion, observer);
        progress.done();
        const double runSeconds = runClock.seconds();
        csv.commit();

        const dem::SiloSummary sum = dem::summarizeSilo(run, s, g, sim);
        if (!profilesPath.empty()) granularShear::writeFileAtomically(profilesPath, profilesCsv(sum, run.bins, g));

        const double cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        const std::size_t mobile = sim.particles.size() - sim.particles.frozen;
        nlohmann::json j;
        j["input"] = granularShear::gravityContactInput(s, sim.threads);
        j["input"].update({{"width", s.width},
                           {"depth", s.depth},
                           {"fill", s.fill},
                           {"orifice", s.orifice},
                           {"fall", s.fall},
                           {"settle_time", s.settleTime},
                           {"time", s.time},
                           {"reinsert_every", s.reinsertEvery},
                           {"insert_height", s.insertHeight},
                           {"transient", s.transient},
                           {"steady_tolerance", s.steadyTolerance},
                           {"blocks", s.blocks}});
        j["units"] = "m = d = g = 1 (m the particle mass): lengths d, times sqrt(d/g), velocities sqrt(g d), "
                     "energies m g d, W (mass rate per unit depth) m g^1/2 d^-3/2, rho_b m d^-3; engine units "
                     "d = rho_s = k_n = 1 (m = pi/6) give g = 6/(pi K). Silo frame: x = 0 on the orifice's centre "
                     "plane, z = 0 at the floor's mean top";
        j["measurement"] =
            "W = m (spheres re-inserted in the averaged part) / (its duration Ly), the averaged part being the "
            "re-insertion intervals that start at or after `transient`; block errors over `blocks` blocks. "
            "beverloo = W / (rho_b sqrt(g) D^1.5), rho_b = m phi_bulk / (pi d^3/6), phi_bulk = solid volume of the "
            "mobile centres in the window |x| <= W/4, z in [H/3, 2H/3] over its volume, averaged over the same "
            "intervals. Profiles: 1 d bins in x across the inner width, slab |z| < 1 d (sphere slices in z, "
            "centres binned in x), phi and mass-weighted v_z; W_orifice_profile = -rho_s sum_k phi_k v_z,k (1 d bins), "
            "the mass flux through the slab averaged over it (a check on W)";
        j["steady_criterion"] = "the mean rates of the first and second halves of the averaged part (blocks/2 "
                                "blocks each) differ by at most max(steady_tolerance W, 3 sqrt(se1^2 + se2^2)), "
                                "with at least `blocks` intervals in each half";
        j["results"] = {{"steady", sum.steady},
                        {"averaged_from", sum.from},
                        {"averaged_to", sum.to},
                        {"intervals", sum.intervals},
                        {"removed", sum.removed},
                        {"removed_total", run.samples.empty() ? 0 : run.samples.back().removed},
                        {"W", statistic(sum.rate)},
                        {"W_first_half", statistic(sum.firstHalf)},
                        {"W_second_half", statistic(sum.secondHalf)},
                        {"phi_bulk", sum.phiBulk},
                        {"rho_bulk", sum.rhoBulk},
                        {"beverloo", {{"mean", sum.beverloo}, {"stderr", sum.beverlooError}}},
                        {"W_orifice_profile", {{"mean", sum.orificeFlux.mean}, {"stderr", sum.orificeFlux.stdError}}},
                        {"mobile_conserved", run.samples.empty() || run.samples.back().mobile == mobile}};
        const double tc = dem::collisionTime(sim.contact.kn, sim.contact.gammaN, sim.contact.meff);
        j["lammps"] = {
            {"comment", "engine units (d = rho_s = k_n = 1, m = pi/6: atom_style sphere, density 1), silo frame; "
                        "pair gran/hooke/history k_n k_t gamma_n gamma_t mu 0, gravity on type 1, type 2 frozen "
                        "(type 2 2 pairs excluded); re-insertion every reinsert_every steps as in siloRun.hpp"},
            {"box", {{"xlo", -g.centre}, {"xhi", sim.box.length.x - g.centre}, {"ylo", 0.0},
                     {"yhi", sim.box.length.y}, {"zlo", -g.floorTop}, {"zhi", sim.box.length.z - g.floorTop}}},
            {"k_n", sim.contact.kn},
            {"gamma_n", sim.contact.gammaN},
            {"k_t", sim.contact.kt},
            {"gamma_t", sim.contact.gammaT},
            {"mu", sim.contact.mu},
            {"dt", sim.dt},
            {"collision_time", tc},
            {"g", units.g},
            {"time_unit", units.time},
            {"diameter", sim.particles.diameter},
            {"density", 1.0},
            {"mass", sim.particles.mass},
            {"drain_z", g.drain - g.floorTop},
            {"insert_z", {g.insertLow - g.floorTop, g.insertHigh - g.floorTop}},
            {"insert_x", {g.insertLeft - g.centre, g.insertRight - g.centre}},
            {"inner_x", {g.innerLeft - g.centre, g.innerRight - g.centre}},
            {"insert_min_distance", g.minDistance},
            {"insert_tries", g.tries},
            {"reinsert_every", s.reinsertEvery},
            {"run_steps", static_cast<std::uint64_t>(std::ceil(s.time * units.time / sim.dt))},
            {"frozen_atoms", sim.particles.frozen},
            {"mobile_atoms", mobile}};
        j["metadata"] = granularShear::gravityMetadata(sim, units, s.seed);
        j["metadata"].update({{"wall_particles", g.walls},
                              {"floor_particles", g.floor},
                              {"plug_particles", plugParticles},
                              {"mobile_particles", mobile},
                              {"wall_roughness", g.wallRoughness},
                              {"floor_roughness", g.floorRoughness},
                              {"settle_time_used", settle.time},
                              {"settle_kinetic_energy", settle.kineticEnergy},
                              {"settled", settle.settled},
                              {"settle_steps", settle.steps},
                              {"cpu_time_s", cpuSeconds},
                              {"settle_time_s", settleSeconds}});
        const granularShear::RunCost cost{0, secondsSince(wallStart), prepareSeconds, runSeconds, false,
                                          std::string(DEM_VERSION) + "+" + DEM_GIT_HASH};
        if (const int status = granularShear::writeSummary(j, sim, run, cost, jsonPath)) return status;
        if (!quiet)
            std::cerr << (sum.steady ? "steady" : "NOT steady") << " over t = " << sum.from << ".." << sum.to
                      << ": W = " << sum.rate.mean << " +- " << sum.rate.stdError << " m g^1/2 d^-3/2, phi_bulk = "
                      << sum.phiBulk << ", W/(rho_b g^1/2 D^1.5) = " << sum.beverloo << "  (" << jsonPath << ")\n";
    } catch (const std::exception& e) {
        progress.done();
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
