#include "sweep.hpp"

#include "resultsTable.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sys/wait.h>
#include <unistd.h>

namespace granular::sweep
{

namespace
{
volatile std::sig_atomic_t stopRequested = 0;

void onStop(int)
{
    stopRequested = 1;
}

std::string clock(double seconds)
{
    const long s = static_cast<long>(seconds + 0.5);
    char b[32];
    std::snprintf(b, sizeof b, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return b;
}

// Why a finished engine produced no row ("" if it did and the row was appended).
std::string collect(const SweepState& state, int status, const SweepSettings& settings, ResultsTable& table)
{
    if (!WIFEXITED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
    if (WEXITSTATUS(status) != 0) return "exit status " + std::to_string(WEXITSTATUS(status));
    try
    {
        std::ifstream in(summaryPath(state, settings.engine));
        if (!in) return "no summary " + summaryPath(state, settings.engine);
        table.append(rowFromSummary(nlohmann::json::parse(in), state));
        return "";
    }
    catch (const nlohmann::json::exception& e)
    {
        return std::string("unreadable summary: ") + e.what();
    }
    catch (const std::runtime_error& e)
    {
        return e.what();
    }
}
}  // namespace

void installStopHandlers()
{
    struct sigaction action{};
    action.sa_handler = onStop;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // no SA_RESTART: waitpid returns EINTR
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

SweepOutcome runSweep(const std::vector<SweepState>& plan, const SweepSettings& settings, std::ostream& progress)
{
    if (settings.jobs < 1) throw std::invalid_argument("--jobs must be >= 1");
    std::filesystem::create_directories(settings.engine.workDirectory);
    ResultsTable table(settings.resultsPath);
    if (table.repaired())
    {
        progress << "granularSweep: cut a torn last line off " << settings.resultsPath << " (that state runs again)\n";
    }

    // Run a private copy of the engine: a rebuild of the original during the
    // sweep must not mix engine versions in one table (or fail with ETXTBSY).
    SweepSettings pinned = settings;
    if (std::filesystem::is_regular_file(settings.engine.executable))
    {
        const std::filesystem::path copy = std::filesystem::path(settings.engine.workDirectory) / ("engine-" + std::to_string(::getpid()));
        std::filesystem::copy_file(settings.engine.executable, copy, std::filesystem::copy_options::overwrite_existing);
        pinned.engine.executable = copy.string();
    }

    SweepOutcome outcome;
    std::vector<SweepState> pending;
    std::set<std::string> seen;
    for (const SweepState& s : plan)
    {
        const std::string key = stateKey(s);
        if (!seen.insert(key).second) continue;
        ++outcome.total;
        if (table.finished(key)) ++outcome.skipped;
        else pending.push_back(s);
    }
    progress << "granularSweep: " << outcome.total << " states, " << outcome.skipped << " already in "
             << settings.resultsPath << ", " << pending.size() << " to run, " << settings.jobs << " at a time\n";

    const auto start = std::chrono::steady_clock::now();
    std::map<pid_t, SweepState> running;
    std::size_t next = 0;
    while ((next < pending.size() && !stopRequested) || !running.empty())
    {
        while (!stopRequested && next < pending.size() && static_cast<int>(running.size()) < settings.jobs)
        {
            running[launchEngine(pending[next], pinned.engine)] = pending[next];
            ++next;
        }
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, 0);
        if (pid < 0)
        {
            if (errno == EINTR && stopRequested)
            {
                for (const auto& [child, state] : running) ::kill(child, SIGTERM);
                continue;
            }
            if (errno == ECHILD) break;
            continue;
        }
        const auto at = running.find(pid);
        if (at == running.end()) continue;
        const SweepState state = at->second;
        running.erase(at);
        const std::string problem = collect(state, status, settings, table);
        if (problem.empty()) ++outcome.finished;
        else
        {
            ++outcome.failed;
            progress << "granularSweep: FAILED " << stateKey(state) << ": " << problem << " (log "
                     << logPath(state, settings.engine) << ")\n";
        }
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const int done = outcome.skipped + outcome.finished;
        const std::size_t remaining = pending.size() - next + running.size();
        const int attempted = outcome.finished + outcome.failed;
        progress << "granularSweep: " << done << "/" << outcome.total << " done, " << running.size() << " running, "
                 << outcome.failed << " failed, elapsed " << clock(elapsed) << ", ETA "
                 << clock(elapsed / attempted * static_cast<double>(remaining)) << std::endl;
    }
    outcome.interrupted = stopRequested != 0;
    if (pinned.engine.executable != settings.engine.executable) std::filesystem::remove(pinned.engine.executable);
    return outcome;
}

}  // namespace granular::sweep
