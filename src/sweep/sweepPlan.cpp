#include "sweepPlan.hpp"

#include "resultsCsv.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace granular::sweep
{

namespace
{
std::string number(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

std::string key(double mu, double phi, double gammaHat, const std::string& contact, double e, double n, double strain,
                double seed)
{
    return "mu=" + number(mu) + " phi=" + number(phi) + " gammaHat=" + number(gammaHat) + " contact=" + contact
           + " e=" + number(e) + " N=" + number(n) + " strain=" + number(strain) + " seed=" + number(seed);
}

struct RangeSpec
{
    double first, last;
    int points;
};

RangeSpec parseRange(const std::string& spec, const std::string& option)
{
    RangeSpec r{};
    char extra = 0;
    if (std::sscanf(spec.c_str(), "%lf:%lf:%d%c", &r.first, &r.last, &r.points, &extra) != 3 || r.points < 1
        || (r.points == 1 && r.first != r.last))
    {
        throw std::invalid_argument(option + " '" + spec + "': expected first:last:points with points >= 1");
    }
    return r;
}
}  // namespace

std::string stateKey(const SweepState& s)
{
    return key(s.mu, s.phi, s.gammaHat, s.contact, s.restitution, s.particles, s.strain, static_cast<double>(s.seed));
}

std::string rowKey(const fit::StateRow& r)
{
    return key(r.mu, r.phi, r.gammaHat, r.contact, r.restitution, r.particles, r.strain, r.seed);
}

std::vector<SweepState> gridStates(const SweepState& common, const std::vector<double>& mus,
                                   const std::vector<double>& phis, const std::vector<double>& rates)
{
    std::vector<SweepState> states;
    for (double mu : mus)
    {
        for (double phi : phis)
        {
            for (double rate : rates)
            {
                SweepState s = common;
                s.mu = mu;
                s.phi = phi;
                s.gammaHat = rate;
                states.push_back(s);
            }
        }
    }
    return states;
}

std::vector<double> linearRange(const std::string& spec, const std::string& option)
{
    const RangeSpec r = parseRange(spec, option);
    std::vector<double> v;
    for (int i = 0; i < r.points; ++i) v.push_back(r.points == 1 ? r.first : r.first + (r.last - r.first) * i / (r.points - 1));
    return v;
}

std::vector<double> logRange(const std::string& spec, const std::string& option)
{
    const RangeSpec r = parseRange(spec, option);
    if (!(r.first > 0.0 && r.last > 0.0)) throw std::invalid_argument(option + " '" + spec + "': a logarithmic range needs positive ends");
    std::vector<double> v;
    for (int i = 0; i < r.points; ++i)
    {
        v.push_back(r.points == 1 ? r.first : r.first * std::pow(r.last / r.first, static_cast<double>(i) / (r.points - 1)));
    }
    return v;
}

std::vector<SweepState> readStateList(const std::string& path, const SweepState& common)
{
    fit::DataSet list;
    try
    {
        list = fit::readResultsFile(path, false);  // a results table without the results
    }
    catch (const std::exception& e)
    {
        throw std::invalid_argument(std::string("state list: ") + e.what());
    }
    std::vector<SweepState> states;
    for (const fit::StateRow& row : list.rows)
    {
        SweepState s = common;
        s.mu = row.mu;
        s.phi = row.phi;
        s.gammaHat = row.gammaHat;
        if (!row.contact.empty()) s.contact = row.contact;
        if (std::isfinite(row.restitution)) s.restitution = row.restitution;
        states.push_back(s);
    }
    return states;
}

}  // namespace granular::sweep
