// granularShear: steady homogeneous simple shear of frictional soft spheres
// with Lees-Edwards boundaries (Chialvo, Sun & Sundaresan 2012). A thin shell
// around the dem library: options, progress, output files.
#include "gitVersion.hpp"
#include "lammpsData.hpp"
#include "outputFiles.hpp"
#include "progress.hpp"
#include "toolCommon.hpp"
#include "shearRun.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>

namespace {

using granularShear::Clock;
using granularShear::Progress;
using granularShear::secondsSince;
using granularShear::checkSettings;
using granularShear::statistic;
using granularShear::stopRequested;

} // namespace

int main(int argc, char** argv)
{
    dem::ShearSettings s;
    std::string contact = "hooke";
    std::string csvPath = "granularShear.csv", jsonPath = "granularShear.json", dataPath;
    bool quiet = false;

    CLI::App app{
        "granularShear: steady simple shear of frictional soft spheres with Lees-Edwards\n"
        "boundaries, contact law and stress of Chialvo, Sun & Sundaresan (2012).\n"
        "Units: particle diameter d = 1, solid density rho_s = 1, normal stiffness k_n = 1,\n"
        "so every input and output is dimensionless: the shear rate is\n"
        "gamma_hat = gamma_dot d / sqrt(k_n/(rho_s d)), stresses are p d/k_n, tau d/k_n.\n"
        "Flow along x, gradient along z; tau = -sigma_xz (positive for positive shear)."};
    app.add_option("--phi", s.phi, "solids volume fraction, (0, 0.74)")->capture_default_str();
    app.add_option("--shear-rate", s.shearRate,
                   "dimensionless shear rate gamma_hat = gamma_dot d/sqrt(k_n/(rho_s d)), > 0")
        ->capture_default_str();
    app.add_option("--mu", s.mu, "Coulomb friction coefficient, >= 0")->capture_default_str();
    app.add_option("--restitution,-e", s.restitution,
                   "normal restitution coefficient e of the LSD contact (sets gamma_n), (0, 1]")
        ->capture_default_str();
    app.add_option("--contact", contact, "contact law: hooke (linear spring-dashpot) or hertz")
        ->capture_default_str();
    app.add_option("--particles,-N", s.particles, "number of spheres (box side >= 4 (d + skin))")
        ->capture_default_str();
    app.add_option("--strain", s.strain, "total shear strain, > 0")->capture_default_str();
    app.add_option("--transient", s.transientStrain,
                   "strain discarded before averaging, [0, strain)")->capture_default_str();
    app.add_option("--kt-ratio", s.ktRatio, "k_t / k_n, > 0")->capture_default_str();
    app.add_option("--gammat-ratio", s.gammaTRatio, "gamma_t / gamma_n, >= 0")->capture_default_str();
    app.add_option("--dt-fraction", s.dtFraction, "time step dt = t_c / this, >= 5")
        ->capture_default_str();
    app.add_option("--dt", s.dt, "explicit time step (overrides --dt-fraction), 0 = off")
        ->capture_default_str();
    app.add_option("--skin", s.skin, "Verlet skin in diameters, (0, 1]")->capture_default_str();
    app.add_option("--threads,-t", s.threads, "worker threads (OpenMP), [1, 256]")->capture_default_str();
    app.add_option("--seed", s.seed, "random seed of the initial packing")->capture_default_str();
    app.add_option("--phi-initial", s.phiInitial,
                   "volume fraction of the random loose packing before compression")
        ->capture_default_str();
    app.add_option("--compression-steps", s.compressionSteps,
                   "steps of the frictionless compression to --phi")->capture_default_str();
    app.add_option("--relax-steps", s.relaxSteps, "steps of relaxation after compression")
        ->capture_default_str();
    app.add_option("--sample-every", s.sampleEvery, "steps between stress samples, >= 1")
        ->capture_default_str();
    app.add_option("--blocks", s.blocks, "blocks for the block-average standard error, >= 2")
        ->capture_default_str();
    app.add_option("--csv", csvPath, "time-series CSV (empty: none)")->capture_default_str();
    app.add_option("--json", jsonPath, "summary JSON")->capture_default_str();
    app.add_option("--write-data", dataPath,
                   "also write the compressed packing as a LAMMPS data file (atom_style sphere)");
    app.add_flag("--quiet,-q", quiet, "no progress line");
    CLI11_PARSE(app, argc, argv);

    if (const int status = checkSettings(s, contact, jsonPath)) return status;

    granularShear::stopOnSignals();
    const auto wallStart = Clock::now();
    Progress progress(!quiet);

    try {
        // A stop during compression leaves runShear nothing to do: the summary
        // is then written with no samples and marked incomplete.
        dem::Simulation sim =
            dem::prepare(s, [&](double f) { progress.show("compress", f, ""); }, &stopRequested);
        if (!dataPath.empty()) dem::writeLammpsData(dataPath, sim.particles, sim.box, 1.0);
        const double prepareSeconds = secondsSince(wallStart);
        const std::uint64_t prepareSteps = sim.steps;

        granularShear::TimeSeriesCsv csv(csvPath);
        dem::ShearObserver observer;
        observer.stop = &stopRequested;
        observer.onSample = [&](const dem::Sample& sample) { csv.write(sample); };
        const auto shearStart = Clock::now();
        observer.onProgress = [&](double strain) {
            const double rate = static_cast<double>(sim.steps - prepareSteps) *
                                static_cast<double>(sim.particles.size()) / secondsSince(shearStart);
            char extra[96];
            std::snprintf(extra, sizeof extra, "strain %.3g/%.3g  %.3g particle-steps/s", strain,
                          s.strain, rate);
            progress.show("shear", strain / s.strain, extra);
        };
        const dem::ShearResult run = dem::runShear(sim, s, observer);
        progress.done();
        const double shearSeconds = secondsSince(shearStart);
        csv.commit();

        const dem::Summary sum = dem::summarize(run.samples, s.transientStrain, s.blocks);
        const double pMean = sum.pressure.mean;
        nlohmann::json j;
        j["input"] = {{"phi", s.phi},
                      {"shear_rate", s.shearRate},
                      {"mu", s.mu},
                      {"restitution", s.restitution},
                      {"contact", dem::contactModelName(s.model)},
                      {"particles", s.particles},
                      {"strain", s.strain},
                      {"transient", s.transientStrain},
                      {"kt_ratio", s.ktRatio},
                      {"gammat_ratio", s.gammaTRatio},
                      {"dt_fraction", s.dtFraction},
                      {"skin", s.skin},
                      {"threads", sim.threads},
                      {"phi_initial", s.phiInitial},
                      {"compression_steps", s.compressionSteps},
                      {"relax_steps", s.relaxSteps},
                      {"sample_every", s.sampleEvery},
                      {"blocks", s.blocks}};
        j["units"] = "d = rho_s = k_n = 1: p = p d/k_n, tau = tau d/k_n, shear_rate = "
                     "gamma_dot d/sqrt(k_n/(rho_s d)); tau = -sigma_xz";
        j["results"] = {{"samples", sum.samples},
                        {"p", statistic(sum.pressure)},
                        {"tau", statistic(sum.shearStress)},
                        {"eta", statistic(sum.stressRatio)},
                        {"Z", statistic(sum.coordination)},
                        {"overlap_mean", statistic(sum.overlapMean)},
                        {"overlap_max", sum.overlapMax},
                        {"pressure_fluctuation", sum.pressureFluctuation},
                        {"granular_temperature", statistic(sum.granularTemperature)},
                        {"inertial_number", pMean > 0.0 ? s.shearRate / std::sqrt(pMean) : 0.0}};
        j["metadata"] = {{"seed", s.seed},
                         {"dt", sim.dt},
                         {"collision_time", dem::collisionTime(sim.contact.kn, sim.contact.gammaN,
                                                               sim.contact.meff)},
                         {"gamma_n", sim.contact.gammaN},
                         {"box", {sim.box.length.x, sim.box.length.y, sim.box.length.z}},
                         {"steps", sim.steps},
                         {"shear_steps", run.steps},
                         {"neighbour_builds", sim.list.builds},
                         {"wall_time_s", secondsSince(wallStart)},
                         {"prepare_time_s", prepareSeconds},
                         {"shear_time_s", shearSeconds},
                         {"shear_particle_steps_per_s",
                          shearSeconds > 0 ? run.steps * static_cast<double>(s.particles) / shearSeconds : 0.0},
                         {"version", std::string(DEM_VERSION) + "+" + DEM_GIT_HASH},
                         {"complete", run.complete}};
        if (!run.failure.empty()) j["metadata"]["failure"] = run.failure;
        granularShear::writeFileAtomically(jsonPath, j.dump(2) + "\n");

        if (sum.overlapMean.mean > 0.07)
            std::cerr << "warning: mean overlap delta/d = " << sum.overlapMean.mean
                      << " exceeds the paper's bound 0.07\n";
        if (const int status = granularShear::endedRunStatus(run, "shear steps")) return status;
        if (!quiet)
            std::cerr << "p = " << sum.pressure.mean << " +- " << sum.pressure.stdError
                      << ", tau = " << sum.shearStress.mean << " +- " << sum.shearStress.stdError
                      << ", eta = " << sum.stressRatio.mean << ", Z = " << sum.coordination.mean
                      << "  (" << jsonPath << ")\n";
    } catch (const std::exception& e) {
        progress.done();
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
