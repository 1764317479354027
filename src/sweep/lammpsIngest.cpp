#include "lammpsIngest.hpp"

#include "measurements.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace granular::sweep
{

namespace
{
std::vector<std::string> words(const std::string& line)
{
    std::istringstream in(line);
    std::vector<std::string> w;
    for (std::string s; in >> s;) w.push_back(s);
    return w;
}

// The number after "(" ... e.g. "(0 0 0) to (7.6 7.6 7.6)": extents product.
double boxVolume(const std::string& line)
{
    double a[3], b[3];
    const auto open = line.find('(');
    if (open == std::string::npos
        || std::sscanf(line.c_str() + open, "(%lf %lf %lf) to (%lf %lf %lf)", &a[0], &a[1], &a[2], &b[0], &b[1], &b[2]) != 6)
    {
        return 0.0;
    }
    return (b[0] - a[0]) * (b[1] - a[1]) * (b[2] - a[2]);
}

double restitutionOf(double kn, double gammaN)
{
    const double meff = M_PI / 12.0;  // two spheres of d = 1, rho_s = 1
    return std::exp(-gammaN * M_PI / std::sqrt(4.0 * kn / meff - gammaN * gammaN));
}
}  // namespace

LammpsRun parseLammpsLog(std::istream& log, const std::string& source)
{
    LammpsRun run;
    for (std::string line; std::getline(log, line);)
    {
        // LAMMPS echoes a command once per variable substitution: use the final form only.
        if (line.find('$') != std::string::npos) continue;
        const std::vector<std::string> w = words(line);
        if (w.empty()) continue;
        if (w[0] == "LAMMPS" && run.version.empty()) run.version = line;
        else if (w[0] == "pair_style" && w.size() >= 7 && w[1].rfind("gran/", 0) == 0)
        {
            run.contact = w[1] == "gran/hertz/history" ? "hertz" : "hooke";
            run.kn = std::stod(w[2]);
            run.gammaN = std::stod(w[4]);
            run.mu = std::stod(w[6]);
        }
        else if (w[0] == "timestep" && w.size() >= 2) run.dt = std::stod(w[1]);
        else if (w[0] == "fix" && w.size() >= 7 && w[3] == "deform")
        {
            for (std::size_t i = 4; i + 2 < w.size(); ++i)
            {
                if (w[i] == "xz" && w[i + 1] == "erate") run.rate = std::stod(w[i + 2]);
            }
        }
        else if (w[0] == "fix" && w.size() >= 4 && w[3] == "ave/time")
        {
            for (std::size_t i = 4; i + 1 < w.size(); ++i)
            {
                if (w[i] == "file") run.seriesFile = w[i + 1];
            }
        }
        else if (line.find(" box = (") != std::string::npos && run.volume == 0.0) run.volume = boxVolume(line);
        else if (w[0] == "Loop" && w.size() >= 12 && w[1] == "time")
        {
            // Loop time of T on P procs for S steps with N atoms (the last run counts)
            run.wallTime = std::stod(w[3]);
            run.steps = std::stod(w[8]);
            run.atoms = std::stoi(w[11]);
        }
    }
    const std::pair<const char*, bool> required[] = {
        {"pair_style gran/...", run.kn > 0.0}, {"timestep", run.dt > 0.0}, {"fix ... deform 1 xz erate", run.rate != 0.0},
        {"fix ... ave/time ... file", !run.seriesFile.empty()}, {"box = (...) to (...)", run.volume > 0.0},
        {"Loop time ... atoms", run.atoms > 0}};
    for (const auto& [what, found] : required)
    {
        if (!found) throw std::runtime_error(source + ": no '" + what + "' line (not a log of validation/lammps/in.shear?)");
    }
    return run;
}

fit::StateRow lammpsRow(const LammpsRun& run, std::istream& series, const std::string& seriesName, double transientStrain,
                        int blocks)
{
    std::vector<dem::Sample> samples;
    for (std::string line; std::getline(series, line);)
    {
        if (line.empty() || line[0] == '#') continue;
        double step, pxx, pyy, pzz, pxz, z;
        if (std::sscanf(line.c_str(), "%lf %lf %lf %lf %lf %lf", &step, &pxx, &pyy, &pzz, &pxz, &z) != 6)
        {
            throw std::runtime_error(seriesName + ": expected 'step Pxx Pyy Pzz Pxz Z', got '" + line + "'");
        }
        dem::Sample s;
        s.time = step * run.dt;
        s.strain = std::fabs(run.rate) * s.time;
        s.pressure = (pxx + pyy + pzz) / 3.0 / run.kn;
        s.shearStress = pxz / run.kn;
        s.coordination = z;
        samples.push_back(s);
    }
    if (samples.size() < static_cast<std::size_t>(2 * blocks)) throw std::runtime_error(seriesName + ": fewer than " + std::to_string(2 * blocks) + " samples");
    double meanShear = 0.0;
    for (const dem::Sample& s : samples) meanShear += s.shearStress;
    if (meanShear < 0.0)
    {
        for (dem::Sample& s : samples) s.shearStress = -s.shearStress;
    }
    const dem::Summary sum = dem::summarize(samples, transientStrain, blocks);
    if (sum.samples < static_cast<std::size_t>(2 * blocks))
    {
        throw std::runtime_error(seriesName + ": fewer than " + std::to_string(2 * blocks) + " samples after the transient strain");
    }

    fit::StateRow row;
    row.mu = run.mu;
    row.phi = run.atoms * M_PI / 6.0 / run.volume;
    row.gammaHat = std::fabs(run.rate) / std::sqrt(run.kn);
    row.contact = run.contact;
    row.restitution = restitutionOf(run.kn, run.gammaN);
    row.particles = run.atoms;
    row.strain = std::fabs(run.rate) * run.steps * run.dt;
    row.dt = run.dt * std::sqrt(run.kn);  // in units of sqrt(m/k_n)
    row.steps = run.steps;
    row.wallTime = run.wallTime;
    row.version = run.version;
    row.pHat = sum.pressure.mean;
    row.pHatErr = sum.pressure.stdError;
    row.tauHat = sum.shearStress.mean;
    row.tauHatErr = sum.shearStress.stdError;
    row.eta = sum.stressRatio.mean;
    row.etaErr = sum.stressRatio.stdError;
    row.Z = sum.coordination.mean;
    row.ZErr = sum.coordination.stdError;
    row.sigmaPOverP = sum.pressureFluctuation;
    row.source = seriesName;
    return row;
}

fit::StateRow ingestLammpsLog(const std::string& logPath, double transientStrain)
{
    std::ifstream log(logPath);
    if (!log) throw std::runtime_error("cannot read " + logPath);
    const LammpsRun run = parseLammpsLog(log, logPath);
    const std::filesystem::path seriesPath = std::filesystem::path(logPath).parent_path() / run.seriesFile;
    std::ifstream series(seriesPath);
    if (!series) throw std::runtime_error(logPath + ": cannot read its series file " + seriesPath.string());
    return lammpsRow(run, series, seriesPath.string(), transientStrain);
}

}  // namespace granular::sweep
