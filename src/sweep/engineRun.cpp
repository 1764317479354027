#include "engineRun.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <functional>
#include <signal.h>
#include <stdexcept>
#include <sys/prctl.h>
#include <unistd.h>

namespace granular::sweep
{

namespace
{
std::string hashName(const SweepState& state)
{
    char b[32];
    std::snprintf(b, sizeof b, "state-%016zx", std::hash<std::string>{}(stateKey(state)));
    return b;
}

std::string number(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

// summary["a"]["b"]... as a number, NaN if absent or not a number.
double numberAt(const nlohmann::json& j, std::initializer_list<const char*> path)
{
    const nlohmann::json* node = &j;
    for (const char* key : path)
    {
        if (!node->is_object() || !node->contains(key)) return std::nan("");
        node = &(*node)[key];
    }
    return node->is_number() ? node->get<double>() : std::nan("");
}
}  // namespace

std::string summaryPath(const SweepState& state, const EngineSettings& settings)
{
    return settings.workDirectory + "/" + hashName(state) + ".json";
}

std::string logPath(const SweepState& state, const EngineSettings& settings)
{
    return settings.workDirectory + "/" + hashName(state) + ".log";
}

std::vector<std::string> engineCommand(const SweepState& s, const EngineSettings& settings)
{
    std::vector<std::string> command = {settings.executable,
                                        "--mu", number(s.mu),
                                        "--phi", number(s.phi),
                                        "--shear-rate", number(s.gammaHat),
                                        "--contact", s.contact,
                                        "--restitution", number(s.restitution),
                                        "--particles", std::to_string(s.particles),
                                        "--strain", number(s.strain),
                                        "--seed", std::to_string(s.seed),
                                        "--threads", std::to_string(settings.threadsPerRun),
                                        "--json", summaryPath(s, settings),
                                        "--csv", "",
                                        "--quiet"};
    command.insert(command.end(), settings.extraArguments.begin(), settings.extraArguments.end());
    return command;
}

pid_t launchEngine(const SweepState& state, const EngineSettings& settings)
{
    const std::vector<std::string> command = engineCommand(state, settings);
    const std::string log = logPath(state, settings);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("cannot fork: ") + std::strerror(errno));
    if (pid > 0) return pid;

    // Child: die with the sweep, write to the log, become the engine.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(126);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0)
    {
        ::dup2(fd, STDOUT_FILENO);
        ::dup2(fd, STDERR_FILENO);
        ::close(fd);
    }
    std::vector<char*> argv;
    for (const std::string& a : command) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    std::fprintf(stderr, "cannot execute %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
}

fit::StateRow rowFromSummary(const nlohmann::json& j, const SweepState& s)
{
    if (j.contains("metadata") && j["metadata"].contains("complete") && !j["metadata"]["complete"].get<bool>())
    {
        throw std::runtime_error("the run was interrupted (summary marked incomplete)");
    }
    fit::StateRow row;
    row.mu = s.mu;
    row.phi = s.phi;
    row.gammaHat = s.gammaHat;
    row.contact = s.contact;
    row.restitution = s.restitution;
    row.particles = s.particles;
    row.strain = s.strain;
    row.seed = static_cast<double>(s.seed);
    row.dt = numberAt(j, {"metadata", "dt"});
    row.steps = numberAt(j, {"metadata", "steps"});
    row.wallTime = numberAt(j, {"metadata", "wall_time_s"});
    if (j.contains("metadata") && j["metadata"].contains("version") && j["metadata"]["version"].is_string())
    {
        row.version = j["metadata"]["version"].get<std::string>();
    }
    row.pHat = numberAt(j, {"results", "p", "mean"});
    row.pHatErr = numberAt(j, {"results", "p", "stderr"});
    row.tauHat = numberAt(j, {"results", "tau", "mean"});
    row.tauHatErr = numberAt(j, {"results", "tau", "stderr"});
    row.eta = numberAt(j, {"results", "eta", "mean"});
    row.etaErr = numberAt(j, {"results", "eta", "stderr"});
    row.inertialNumber = numberAt(j, {"results", "inertial_number"});
    row.Z = numberAt(j, {"results", "Z", "mean"});
    row.ZErr = numberAt(j, {"results", "Z", "stderr"});
    row.sigmaPOverP = numberAt(j, {"results", "pressure_fluctuation"});
    row.overlap = numberAt(j, {"results", "overlap_mean", "mean"});
    if (!std::isfinite(row.pHat)) throw std::runtime_error("the summary has no results.p.mean");
    return row;
}

}  // namespace granular::sweep
