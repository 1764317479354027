// What two threads of one process can do on this machine when they share no
// data: two copies of the benchmark simulation, each stepped by its own
// thread (single-threaded engine), with a barrier after every step as in the
// threaded engine. Their combined speed over one copy alone is the ceiling
// against which granularShear --threads 2 is measured (benchmark.py).
#include "shearRun.hpp"
#include "simulation.hpp"
#include "spinBarrier.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <thread>

namespace {

double seconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

} // namespace

int main(int argc, char** argv)
{
    CLI::App app{"Speed of two independent simulations in two threads over one (particle-steps/s)"};
    dem::ShearSettings s;
    s.phi = 0.58;
    s.mu = 0.5;
    s.shearRate = 1e-2;
    s.compressionSteps = 2000;
    s.relaxSteps = 500;
    std::uint64_t steps = 10000;
    app.add_option("--particles,-N", s.particles, "spheres per copy")->capture_default_str()->check(CLI::Range(100, 1000000));
    app.add_option("--steps", steps, "shear steps per measurement, >= 100")->capture_default_str()->check(CLI::Range(100, 100000000));
    CLI11_PARSE(app, argc, argv);

    dem::Simulation base = dem::prepare(s);
    dem::startShear(base, s.shearRate);
    dem::advance(base, 500);

    dem::Simulation one = base;
    double t0 = seconds();
    dem::advance(one, steps);
    const double alone = static_cast<double>(steps * s.particles) / (seconds() - t0);

    dem::Simulation a = base, b = base;
    dem::SpinBarrier barrier(2);
    const auto run = [&](dem::Simulation& sim) {
        for (std::uint64_t k = 0; k < steps; ++k) {
            dem::step(sim);
            barrier.wait();
        }
    };
    t0 = seconds();
    std::thread other([&] { run(b); });
    run(a);
    other.join();
    const double together = static_cast<double>(2 * steps * s.particles) / (seconds() - t0);
    std::printf("{\"one_copy\": %.4g, \"two_copies_two_threads\": %.4g, \"ratio\": %.3f}\n", alone, together,
                together / alone);
    return 0;
}
