#ifndef GRANULAR_SWEEP_ENGINE_RUN_HPP
#define GRANULAR_SWEEP_ENGINE_RUN_HPP

#include "sweepPlan.hpp"

#include "dataSet.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <sys/types.h>
#include <vector>

namespace granular::sweep
{

// How one state is run: the granularShear executable (or a stand-in with the
// same command line and summary JSON), extra arguments passed through
// unchanged, and a work directory for each run's summary and log.
struct EngineSettings
{
    std::string executable;
    std::vector<std::string> extraArguments;
    std::string workDirectory;
    int threadsPerRun = 1;
};

// The command line for one state:
//   EXE --mu M --phi P --shear-rate G --contact C --restitution E --particles N
//       --strain S --seed K --threads T --json WORK/state-HASH.json --csv "" --quiet EXTRA...
std::vector<std::string> engineCommand(const SweepState& state, const EngineSettings& settings);

// Summary JSON and log paths of a state in the work directory.
std::string summaryPath(const SweepState& state, const EngineSettings& settings);
std::string logPath(const SweepState& state, const EngineSettings& settings);

// Starts the run in a child process (stdout/stderr to the log; the child is
// killed if the sweep dies, PR_SET_PDEATHSIG). Throws std::runtime_error if
// fork fails.
pid_t launchEngine(const SweepState& state, const EngineSettings& settings);

// A results row from granularShear's summary JSON: the state as planned (so
// that its key matches the plan), the averages with block-average standard
// errors and the reproduction metadata. Throws std::runtime_error if the
// summary is incomplete or lacks the pressure.
fit::StateRow rowFromSummary(const nlohmann::json& summary, const SweepState& state);

}  // namespace granular::sweep

#endif
