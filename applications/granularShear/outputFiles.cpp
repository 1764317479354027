#include "outputFiles.hpp"

#include <cstdio>
#include <stdexcept>

namespace granularShear {

namespace {

void renameInto(const std::string& tmp, const std::string& path)
{
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
        throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

} // namespace

TimeSeriesCsv::TimeSeriesCsv(const std::string& path) : path_(path)
{
    if (path_.empty()) return;
    out_.open(path_ + ".tmp");
    if (!out_) throw std::runtime_error("cannot write " + path_ + ".tmp");
    out_.precision(10);
    out_ << "time,strain,p,tau,eta,Z,overlap_mean,overlap_max,granular_temperature,"
            "sigma_xx,sigma_yy,sigma_zz,sigma_xz,sigma_zx,kinetic_p\n";
}

void TimeSeriesCsv::write(const dem::Sample& s)
{
    if (path_.empty()) return;
    const double eta = s.pressure != 0.0 ? s.shearStress / s.pressure : 0.0;
    out_ << s.time << ',' << s.strain << ',' << s.pressure << ',' << s.shearStress << ',' << eta << ','
         << s.coordination << ',' << s.overlapMean << ',' << s.overlapMax << ','
         << s.granularTemperature << ',' << s.stress(0, 0) << ',' << s.stress(1, 1) << ','
         << s.stress(2, 2) << ',' << s.stress(0, 2) << ',' << s.stress(2, 0) << ','
         << s.kineticStress.trace() / 3.0 << '\n';
}

void TimeSeriesCsv::commit()
{
    if (path_.empty()) return;
    out_.close();
    if (!out_) throw std::runtime_error("error writing " + path_ + ".tmp");
    renameInto(path_ + ".tmp", path_);
}

void writeFileAtomically(const std::string& path, const std::string& text)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) throw std::runtime_error("cannot write " + tmp);
        out << text;
        if (!out) throw std::runtime_error("error writing " + tmp);
    }
    renameInto(tmp, path);
}

} // namespace granularShear
