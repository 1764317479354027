#ifndef GRANULAR_SWEEP_SWEEP_HPP
#define GRANULAR_SWEEP_SWEEP_HPP

#include "engineRun.hpp"
#include "sweepPlan.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace granular::sweep
{

struct SweepSettings
{
    std::string resultsPath;
    int jobs = 2;                 // engine processes at once
    EngineSettings engine;
};

struct SweepOutcome
{
    int total = 0;                // distinct states planned
    int skipped = 0;              // already in the results table
    int finished = 0;             // run and appended now
    int failed = 0;               // run, but no row (non-zero exit, incomplete or unreadable summary)
    bool interrupted = false;     // stopped by SIGINT/SIGTERM
};

// Runs every planned state that the results table does not hold yet, `jobs` at
// a time, appending each as it finishes (see ResultsTable). Duplicate states in
// the plan are run once. Progress ("done/total, running, failed, ETA") goes to
// `progress` after every finished state. A failed state is reported with its
// log file and not retried in this run; the next run retries it. The engine
// executable is copied into the work directory at the start and the copy is
// run, so that rebuilding granularShear during a sweep does not mix versions.
SweepOutcome runSweep(const std::vector<SweepState>& plan, const SweepSettings& settings, std::ostream& progress);

// SIGINT/SIGTERM make runSweep stop launching, terminate the running engines
// and return with interrupted = true.
void installStopHandlers();

}  // namespace granular::sweep

#endif
