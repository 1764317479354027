// How far apart the machine's two CPUs are: the one-way latency of handing a
// cache line from CPU 0 to CPU 1 and back (ping-pong), in nanoseconds. On a
// virtual machine the host may place the two vCPUs on cores of one die
// (tens of ns) or of two (hundreds), and may move them while it runs; every
// line of particle data that two threads share costs about this much, so
// benchmark.py records it beside each two-thread run.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

namespace {

bool pinTo(int cpu)
{
#if defined(__linux__)
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
#else
    (void)cpu;
    return false;
#endif
}

// Round trips of a counter between two threads: each waits for its turn
// (the other's last increment) and passes the line back.
double oneWayNanoseconds(int cpuA, int cpuB, long roundTrips)
{
    alignas(64) std::atomic<long> turn{0};
    const auto play = [&](long first) {
        for (long k = first; k < 2 * roundTrips; k += 2) {
            while (turn.load(std::memory_order_acquire) != k) {
            }
            turn.store(k + 1, std::memory_order_release);
        }
    };
    std::thread partner([&] {
        pinTo(cpuB);
        play(1);
    });
    pinTo(cpuA);
    const auto start = std::chrono::steady_clock::now();
    play(0);
    partner.join();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return seconds / (2.0 * static_cast<double>(roundTrips)) * 1e9;
}

} // namespace

int main(int argc, char** argv)
{
    CLI::App app{"One-way core-to-core latency between two CPUs (cache-line ping-pong), as JSON"};
    int cpuA = 0, cpuB = 1, trials = 5;
    long roundTrips = 20000;
    app.add_option("--cpu", cpuA, "first CPU")->capture_default_str()->check(CLI::NonNegativeNumber);
    app.add_option("--partner", cpuB, "second CPU")->capture_default_str()->check(CLI::NonNegativeNumber);
    app.add_option("--round-trips", roundTrips, "round trips per trial")->capture_default_str()->check(CLI::Range(100L, 100000000L));
    app.add_option("--trials", trials, "trials (the median is reported)")->capture_default_str()->check(CLI::Range(1, 1000));
    CLI11_PARSE(app, argc, argv);
    const unsigned cpus = std::thread::hardware_concurrency();
    if (static_cast<unsigned>(std::max(cpuA, cpuB)) >= cpus || cpuA == cpuB) {
        std::fprintf(stderr, "error: --cpu and --partner must be two different CPUs in [0, %u)\n", cpus);
        return 2;
    }
    std::vector<double> ns;
    for (int k = 0; k < trials; ++k) ns.push_back(oneWayNanoseconds(cpuA, cpuB, roundTrips));
    std::sort(ns.begin(), ns.end());
    std::printf("{\"cpus\": [%d, %d], \"one_way_ns\": %.1f, \"min_ns\": %.1f, \"max_ns\": %.1f}\n", cpuA, cpuB,
                ns[ns.size() / 2], ns.front(), ns.back());
    return 0;
}
