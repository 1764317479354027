// granularSweep's resume/skip logic against a fake engine: a shell script with
// granularShear's command line that writes a summary JSON of the same shape.
#include "resultsCsv.hpp"
#include "lammpsIngest.hpp"
#include "resultsTable.hpp"
#include "sweep.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace granular;
using namespace granular::sweep;
namespace fs = std::filesystem;

namespace
{
// Fails (exit 3) for phi listed in DIR/fail, sleeps DIR/sleep seconds, logs each
// call to DIR/calls; DIR is written into the script (the sweep runs a copy of it).
const char* const fakeEngine = R"SH(
while [ $# -gt 0 ]; do
  case "$1" in
    --phi) phi=$2; shift ;;
    --shear-rate) rate=$2; shift ;;
    --mu) mu=$2; shift ;;
    --json) json=$2; shift ;;
  esac
  shift
done
echo "$mu $phi $rate" >> "$dir/calls"
[ -f "$dir/sleep" ] && sleep "$(cat "$dir/sleep")"
if [ -f "$dir/fail" ] && grep -qx "$phi" "$dir/fail"; then echo "fake failure" >&2; exit 3; fi
cat > "$json" <<END
{"results": {"p": {"mean": $phi, "stderr": 0.001}, "tau": {"mean": 0.2, "stderr": 0.01},
             "eta": {"mean": 0.4, "stderr": 0.01}, "Z": {"mean": 4.1, "stderr": 0.1},
             "overlap_mean": {"mean": 0.01}, "pressure_fluctuation": 0.3, "inertial_number": 0.1},
 "metadata": {"seed": 1, "dt": 0.03, "steps": 1000, "wall_time_s": 0.1, "version": "fake", "complete": true}}
END
)SH";

struct FakeSweep
{
    fs::path dir;
    SweepSettings settings;

    explicit FakeSweep(const std::string& name)
    {
        dir = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
        const fs::path engine = dir / "fakeShear";
        std::ofstream(engine) << "#!/bin/sh\ndir='" << dir.string() << "'" << fakeEngine;
        fs::permissions(engine, fs::perms::owner_all);
        settings.resultsPath = (dir / "results.csv").string();
        settings.jobs = 2;
        settings.engine.executable = engine.string();
        settings.engine.workDirectory = (dir / "work").string();
    }
    ~FakeSweep() { fs::remove_all(dir); }

    void write(const char* file, const std::string& text) const { std::ofstream(dir / file) << text; }

    int calls() const
    {
        std::ifstream in(dir / "calls");
        int n = 0;
        for (std::string line; std::getline(in, line);) ++n;
        return n;
    }

    SweepOutcome run(const std::vector<SweepState>& plan) const
    {
        std::ostringstream progress;
        return runSweep(plan, settings, progress);
    }

    std::vector<std::string> keys() const
    {
        std::vector<std::string> k;
        for (const fit::StateRow& r : fit::readResultsFile(settings.resultsPath).rows) k.push_back(rowKey(r));
        return k;
    }
};

std::vector<SweepState> plan()
{
    return gridStates(SweepState{}, {0.5}, {0.56, 0.57, 0.58}, {1e-3, 1e-2});
}
}  // namespace

TEST(GranularSweep, RestartSkipsFinishedStatesAndRetriesFailedOnes)
{
    FakeSweep sweep("sweepResume");
    sweep.write("fail", "0.57\n");
    const SweepOutcome first = sweep.run(plan());
    EXPECT_EQ(first.total, 6);
    EXPECT_EQ(first.finished, 4);
    EXPECT_EQ(first.failed, 2);
    EXPECT_EQ(sweep.keys().size(), 4u);

    fs::remove(sweep.dir / "fail");
    const SweepOutcome second = sweep.run(plan());
    EXPECT_EQ(second.skipped, 4);
    EXPECT_EQ(second.finished, 2);
    EXPECT_EQ(sweep.calls(), 8) << "only the two failed states ran again";

    const SweepOutcome third = sweep.run(plan());
    EXPECT_EQ(third.skipped, 6);
    EXPECT_EQ(third.finished, 0);
    EXPECT_EQ(sweep.calls(), 8);
    const std::vector<std::string> keys = sweep.keys();
    EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()).size(), 6u) << "no state twice";
}

TEST(GranularSweep, RowsCarryTheStateTheAveragesAndTheMetadata)
{
    FakeSweep sweep("sweepRow");
    std::vector<SweepState> one = {plan()[3]};
    one[0].particles = 1234;
    one[0].seed = 9;
    ASSERT_EQ(sweep.run(one).finished, 1);
    const fit::DataSet data = fit::readResultsFile(sweep.settings.resultsPath);
    ASSERT_EQ(data.rows.size(), 1u);
    const fit::StateRow& r = data.rows[0];
    EXPECT_DOUBLE_EQ(r.phi, 0.57);
    EXPECT_DOUBLE_EQ(r.gammaHat, 1e-2);
    EXPECT_EQ(r.particles, 1234);
    EXPECT_EQ(r.seed, 9);
    EXPECT_EQ(r.contact, "hooke");
    EXPECT_DOUBLE_EQ(r.pHat, 0.57);
    EXPECT_DOUBLE_EQ(r.pHatErr, 0.001);
    EXPECT_DOUBLE_EQ(r.sigmaPOverP, 0.3);
    EXPECT_DOUBLE_EQ(r.dt, 0.03);
    EXPECT_EQ(r.version, "fake");
}

TEST(GranularSweep, DuplicateStatesRunOnce)
{
    FakeSweep sweep("sweepDuplicates");
    const std::vector<SweepState> once = plan();
    std::vector<SweepState> twice = once;
    twice.insert(twice.end(), once.begin(), once.end());
    const SweepOutcome outcome = sweep.run(twice);
    EXPECT_EQ(outcome.total, 6);
    EXPECT_EQ(sweep.calls(), 6);
}

TEST(GranularSweep, TornLastLineIsCutAndItsStateRunsAgain)
{
    FakeSweep sweep("sweepTorn");
    sweep.run(plan());
    // Simulate a crash in the middle of writing the last row.
    std::string text;
    {
        std::ifstream in(sweep.settings.resultsPath);
        std::stringstream s;
        s << in.rdbuf();
        text = s.str();
    }
    text.resize(text.size() - 20);
    std::ofstream(sweep.settings.resultsPath, std::ios::trunc) << text;

    std::ostringstream progress;
    const SweepOutcome outcome = runSweep(plan(), sweep.settings, progress);
    EXPECT_NE(progress.str().find("torn last line"), std::string::npos);
    EXPECT_EQ(outcome.skipped, 5);
    EXPECT_EQ(outcome.finished, 1);
    EXPECT_EQ(sweep.keys().size(), 6u);
}

TEST(GranularSweep, ASecondSweepOnTheSameTableIsRefused)
{
    FakeSweep sweep("sweepLock");
    ResultsTable first(sweep.settings.resultsPath);
    EXPECT_THROW(ResultsTable second(sweep.settings.resultsPath), std::runtime_error);
}

TEST(GranularSweep, SigkillLosesAtMostTheRunningStates)
{
    FakeSweep sweep("sweepKill");
    sweep.write("sleep", "0.5\n");
    const std::vector<std::string> args = {GRANULAR_SWEEP_EXE, "--mu", "0.5", "--phi", "0.55,0.56,0.57,0.58",
                                           "--shear-rate", "1e-3,1e-2", "--jobs", "2",
                                           "--engine", sweep.settings.engine.executable,
                                           "--output", sweep.settings.resultsPath,
                                           "--work-dir", sweep.settings.engine.workDirectory};
    auto start = [&] {
        const pid_t pid = ::fork();
        if (pid == 0)
        {
            std::vector<char*> argv;
            for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
            argv.push_back(nullptr);
            std::freopen("/dev/null", "w", stderr);
            ::execv(argv[0], argv.data());
            ::_exit(127);
        }
        return pid;
    };
    const pid_t pid = start();
    // Kill it once a few rows are in (8 states x 0.5 s / 2 jobs = 2 s in all).
    for (int i = 0; i < 200 && (!fs::exists(sweep.settings.resultsPath) || sweep.keys().size() < 3); ++i)
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    const std::size_t before = sweep.keys().size();  // readable: whole rows only
    EXPECT_GE(before, 3u);
    EXPECT_LT(before, 8u);
    const int callsBefore = sweep.calls();

    const pid_t again = start();
    ::waitpid(again, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    const std::vector<std::string> keys = sweep.keys();
    EXPECT_EQ(keys.size(), 8u);
    EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()).size(), 8u);
    EXPECT_LE(sweep.calls() - callsBefore, static_cast<int>(8 - before)) << "finished states are not rerun";
}

TEST(GranularSweep, RangesAndGrids)
{
    const std::vector<double> phi = linearRange("0.55:0.60:6", "--phi-range");
    ASSERT_EQ(phi.size(), 6u);
    EXPECT_DOUBLE_EQ(phi[0], 0.55);
    EXPECT_NEAR(phi[1], 0.56, 1e-15);
    const std::vector<double> rate = logRange("1e-4:1e-1:4", "--rate-range");
    ASSERT_EQ(rate.size(), 4u);
    EXPECT_NEAR(rate[1], 1e-3, 1e-15);
    EXPECT_THROW(linearRange("0.55:0.60", "--phi-range"), std::invalid_argument);
    EXPECT_THROW(logRange("0:1:3", "--rate-range"), std::invalid_argument);
    EXPECT_EQ(gridStates(SweepState{}, {0.1, 0.5}, phi, rate).size(), 48u);
}

namespace
{
// A log as LAMMPS writes it for validation/lammps/in.shear (commands echoed
// with the variables substituted), 1000 atoms in a 10^3 box.
const char* const lammpsLog = R"LOG(LAMMPS (2 Aug 2023 - Update 3)
units           lj
read_data       state.data
  triclinic box = (0.0000000 0.0000000 0.0000000) to (10 10 10) with tilt (0.0000000 0.0000000 0.0000000)
  1000 atoms
pair_style      gran/hooke/history ${kn} ${kt} ${gn} 0.0 ${mu} 0
pair_style      gran/hooke/history 1 ${kt} ${gn} 0.0 ${mu} 0
pair_style      gran/hooke/history 1 0.2857142857 0.8 0.0 0.5 0
timestep        0.03
fix             shear all deform 1 xz erate 0.001 remap v flip yes
fix             series all ave/time 10 1 10 c_pdef[1] c_pdef[2] c_pdef[3] c_pdef[5] v_Z file ${out}
fix             series all ave/time 10 1 10 c_pdef[1] c_pdef[2] c_pdef[3] c_pdef[5] v_Z file series.txt
run             40000
Loop time of 123.5 on 2 procs for 40000 steps with 1000 atoms
)LOG";
}  // namespace

TEST(LammpsIngest, LogAndSeriesGiveAResultsRow)
{
    std::istringstream log(lammpsLog);
    const LammpsRun run = parseLammpsLog(log, "log.lammps");
    EXPECT_EQ(run.atoms, 1000);
    EXPECT_EQ(run.seriesFile, "series.txt");
    EXPECT_EQ(run.contact, "hooke");

    // Strain 1.2 in all; the first 0.2 (a transient with other values) is dropped.
    std::ostringstream series;
    series << "# Time-averaged data for fix series\n# TimeStep c_pdef[1] c_pdef[2] c_pdef[3] c_pdef[5] v_Z\n";
    for (int step = 10; step <= 40000; step += 10)
    {
        const bool transient = step * 0.03 * 0.001 < 0.2;
        const double wobble = (step / 10) % 2 ? 1e-4 : -1e-4;
        const double p = transient ? 5e-3 : 1e-3 + wobble;
        series << step << " " << p + 1e-4 << " " << p << " " << p - 1e-4 << " " << -0.4 * p << " " << (transient ? 3.0 : 4.2) << "\n";
    }
    std::istringstream in(series.str());
    const fit::StateRow row = lammpsRow(run, in, "series.txt", 0.2);
    EXPECT_NEAR(row.phi, 1000 * M_PI / 6 / 1000, 1e-12);
    EXPECT_DOUBLE_EQ(row.gammaHat, 1e-3);
    EXPECT_DOUBLE_EQ(row.mu, 0.5);
    EXPECT_NEAR(row.strain, 1.2, 1e-12);
    EXPECT_NEAR(row.pHat, 1e-3, 1e-9);
    EXPECT_NEAR(row.eta, 0.4, 1e-9) << "tau = |Pxz|";
    EXPECT_NEAR(row.Z, 4.2, 1e-12);
    EXPECT_NEAR(row.sigmaPOverP, 0.1, 1e-3);
    // gamma_n = 0.8 with k_n = 1, m_eff = pi/12: e = exp(-0.8 pi / sqrt(48/pi - 0.64)), evaluated independently.
    EXPECT_NEAR(row.restitution, 0.518466, 1e-5);
    EXPECT_EQ(row.version, "LAMMPS (2 Aug 2023 - Update 3)");
}

TEST(LammpsIngest, MissingCommandIsNamed)
{
    std::istringstream log("LAMMPS (x)\ntimestep 0.03\n");
    try
    {
        parseLammpsLog(log, "log.lammps");
        FAIL();
    }
    catch (const std::runtime_error& e)
    {
        EXPECT_NE(std::string(e.what()).find("log.lammps: no 'pair_style gran/...' line"), std::string::npos) << e.what();
    }
}
