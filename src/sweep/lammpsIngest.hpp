#ifndef GRANULAR_SWEEP_LAMMPS_INGEST_HPP
#define GRANULAR_SWEEP_LAMMPS_INGEST_HPP

#include "dataSet.hpp"

#include <istream>
#include <string>

namespace granular::sweep
{

// Results rows from runs of the LAMMPS reference deck validation/lammps/in.shear
// (units lj with d = rho_s = 1, so pHat = p/k_n and gammaHat = rate/sqrt(k_n)).
// From the log (commands are echoed with the variables substituted):
//   pair_style gran/hooke/history kn kt gn gt mu damp   -> k_n, gamma_n, mu, contact
//                                                          (gran/hertz/history -> hertz)
//   timestep dt;  fix ... deform 1 xz erate RATE;  fix ... ave/time ... file SERIES
//   "orthogonal|triclinic box = (x0 y0 z0) to (x1 y1 z1)"  -> volume; phi = N (pi/6) / V
//   "Loop time of T on P procs for S steps with N atoms"   -> wall time, steps, N
//   first line "LAMMPS (version)"                          -> version
// e = exp(-gamma_n pi / sqrt(4 k_n/m_eff - gamma_n^2)) with m_eff = pi/12 (the
// paper's definition for the linear spring-dashpot).
// From the series (fix ave/time rows: step Pxx Pyy Pzz Pxz Z): p = (Pxx+Pyy+Pzz)/3,
// tau = |Pxz| with the sign of its mean, averaged with block errors (the DEM's
// dem::summarize) after the transient strain.
struct LammpsRun
{
    double kn = 0.0, gammaN = 0.0, mu = 0.0, dt = 0.0, rate = 0.0, volume = 0.0;
    int atoms = 0;
    double steps = 0.0, wallTime = 0.0;
    std::string contact, seriesFile, version;
};

// Throws std::runtime_error naming the source and the missing command/line.
LammpsRun parseLammpsLog(std::istream& log, const std::string& sourceName);

fit::StateRow lammpsRow(const LammpsRun& run, std::istream& series, const std::string& seriesName,
                        double transientStrain, int blocks = 10);

// Both from files: the series path is the log's "file" argument, relative to the log's folder.
fit::StateRow ingestLammpsLog(const std::string& logPath, double transientStrain);

}  // namespace granular::sweep

#endif
