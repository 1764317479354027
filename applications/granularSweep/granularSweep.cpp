// granularSweep: runs a grid or list of steady simple-shear states through
// granularShear, several at once, into one results table for granularFit.

#include "lammpsIngest.hpp"
#include "resultsTable.hpp"
#include "sweep.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <unistd.h>

using namespace granular::sweep;

namespace
{
// granularShear beside this executable, else on PATH.
std::string defaultEngine()
{
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error)
    {
        const std::filesystem::path sibling = self.parent_path() / "granularShear";
        if (std::filesystem::exists(sibling)) return sibling.string();
    }
    return "granularShear";
}
}  // namespace

int main(int argc, char** argv)
{
    SweepState common;
    std::vector<double> mus, phis, rates;
    std::string phiRange, rateRange, stateList;
    SweepSettings settings;
    settings.resultsPath = "results.csv";
    settings.engine.executable = defaultEngine();
    bool dryRun = false;
    std::vector<std::string> lammpsLogs;
    double lammpsTransient = 1.0;

    CLI::App app{"granularSweep: runs every combination of --mu x --phi x --shear-rate (or the states of --states)\n"
                 "through granularShear, --jobs at a time, appending each finished state as one row to the results\n"
                 "table (CSV, one write + fsync per row). Rerunning the same command skips the states already in the\n"
                 "table; a killed sweep (even SIGKILL) loses only the states that were running. Progress with ETA on\n"
                 "stderr. Units are the paper's: gammaHat = gammaDot d/sqrt(k/(rho_s d)), pHat = p d/k."};
    app.add_option("--mu", mus, "friction coefficients (comma separated)")->delimiter(',');
    app.add_option("--phi", phis, "volume fractions (comma separated)")->delimiter(',');
    app.add_option("--phi-range", phiRange, "volume fractions first:last:points (linear)");
    app.add_option("--shear-rate", rates, "dimensionless shear rates gammaHat (comma separated)")->delimiter(',');
    app.add_option("--rate-range", rateRange, "shear rates first:last:points (logarithmic)");
    app.add_option("--states", stateList, "CSV list of states (columns mu, phi, gammaHat; optional contact, e) "
                                          "instead of the grid");
    app.add_option("--contact", common.contact, "contact law: hooke or hertz")->capture_default_str();
    app.add_option("--restitution,-e", common.restitution, "restitution coefficient")->capture_default_str();
    app.add_option("--particles,-N", common.particles, "particles per run")->capture_default_str();
    app.add_option("--strain", common.strain, "total shear strain per run")->capture_default_str();
    app.add_option("--seed", common.seed, "seed of every run's initial packing")->capture_default_str();
    app.add_option("--output,-o", settings.resultsPath, "results table (appended to)")->capture_default_str();
    app.add_option("--jobs,-j", settings.jobs, "engine processes at once, >= 1")->capture_default_str()->check(CLI::PositiveNumber);
    app.add_option("--threads-per-run", settings.engine.threadsPerRun, "granularShear --threads")->capture_default_str();
    app.add_option("--engine", settings.engine.executable, "granularShear executable")->capture_default_str();
    app.add_option("--work-dir", settings.engine.workDirectory, "per-run summaries and logs (default: OUTPUT.work)");
    app.add_option("--engine-args", settings.engine.extraArguments,
                   "further granularShear arguments, passed unchanged (not part of the state key), "
                   "e.g. --engine-args=--transient,2")->delimiter(',');
    app.add_option("--ingest-lammps", lammpsLogs, "instead of running: append the states of these LAMMPS logs of "
                                                  "validation/lammps/in.shear (and their series files) to --output")
        ->check(CLI::ExistingFile);
    app.add_option("--lammps-transient", lammpsTransient, "strain discarded at the start of each LAMMPS series")
        ->capture_default_str();
    app.add_flag("--dry-run", dryRun, "print the engine command lines of the states still to run, run nothing");
    CLI11_PARSE(app, argc, argv);

    try
    {
        if (!lammpsLogs.empty())
        {
            ResultsTable table(settings.resultsPath);
            int added = 0;
            for (const std::string& log : lammpsLogs)
            {
                const granular::fit::StateRow row = ingestLammpsLog(log, lammpsTransient);
                if (table.finished(rowKey(row)))
                {
                    std::cerr << "granularSweep: " << log << ": state already in " << settings.resultsPath << ", skipped\n";
                    continue;
                }
                table.append(row);
                ++added;
            }
            std::cerr << "granularSweep: ingested " << added << " of " << lammpsLogs.size() << " LAMMPS runs into "
                      << settings.resultsPath << "\n";
            return 0;
        }
        if (!phiRange.empty()) for (double p : linearRange(phiRange, "--phi-range")) phis.push_back(p);
        if (!rateRange.empty()) for (double r : logRange(rateRange, "--rate-range")) rates.push_back(r);
        std::vector<SweepState> plan;
        if (!stateList.empty()) plan = readStateList(stateList, common);
        else
        {
            if (mus.empty() || phis.empty() || rates.empty())
            {
                throw std::invalid_argument("give --states, or --mu, --phi (or --phi-range) and --shear-rate (or --rate-range)");
            }
            plan = gridStates(common, mus, phis, rates);
        }
        if (settings.engine.workDirectory.empty()) settings.engine.workDirectory = settings.resultsPath + ".work";
        if (dryRun)
        {
            for (const SweepState& s : plan)
            {
                for (const std::string& word : engineCommand(s, settings.engine)) std::cout << (word.empty() ? "''" : word) << " ";
                std::cout << "\n";
            }
            return 0;
        }
        installStopHandlers();
        const SweepOutcome outcome = runSweep(plan, settings, std::cerr);
        std::cerr << "granularSweep: " << outcome.finished << " run, " << outcome.skipped << " skipped, " << outcome.failed
                  << " failed of " << outcome.total << (outcome.interrupted ? " (interrupted)" : "") << "\n";
        if (outcome.interrupted) return 130;
        return outcome.failed > 0 ? 2 : 0;
    }
    catch (const std::exception& e)
    {
        std::cerr << "granularSweep: error: " << e.what() << "\n";
        return 1;
    }
}
