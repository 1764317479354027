#include "criticalVolumeFraction.hpp"

#include "fitDataError.hpp"

#include "pressureLaw.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace granular::fit
{

namespace
{
std::string frictionLabel(double mu)
{
    std::ostringstream os;
    os << "mu = " << mu;
    return os.str();
}

// Rows grouped by volume fraction (merged within 1e-9), each sorted by gammaHat.
std::map<double, std::vector<StateRow>> isochores(const DataSet& data)
{
    std::map<double, std::vector<StateRow>> byPhi;
    const std::vector<double> phis = distinctValues(data, &StateRow::phi);
    for (const StateRow& row : data.rows)
    {
        const auto nearest = std::min_element(phis.begin(), phis.end(), [&](double a, double b) {
            return std::fabs(a - row.phi) < std::fabs(b - row.phi);
        });
        byPhi[*nearest].push_back(row);
    }
    for (auto& [phi, rows] : byPhi)
    {
        std::sort(rows.begin(), rows.end(), [](const StateRow& a, const StateRow& b) { return a.gammaHat < b.gammaHat; });
    }
    return byPhi;
}

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void requireUsablePressures(const DataSet& data, const std::string& label)
{
    for (const StateRow& row : data.rows)
    {
        if (!(row.pHat > 0.0) || !(row.gammaHat > 0.0) || !(row.phi > 0.0 && row.phi < 1.0))
        {
            throw FitDataError(row.source + ": " + label + ": a state needs phi in (0, 1), gammaHat > 0 and pHat > 0 for the pressure fit");
        }
    }
}
}  // namespace

SeparatrixEstimate separatrixPhiC(const DataSet& oneFriction, const ModelConstants& fixed, double lowRateMax)
{
    const DataSet data = filtered(oneFriction, [&](const StateRow& r) { return r.gammaHat <= lowRateMax; });
    const double mu = data.rows.empty() ? 0.0 : data.rows.front().mu;
    const std::string label = frictionLabel(mu);
    if (data.rows.empty())
    {
        std::ostringstream os;
        os << oneFriction.source << ": no state with gammaHat <= " << lowRateMax << " for the phiC separatrix";
        throw FitDataError(os.str());
    }
    requireUsablePressures(data, label);
    const auto byPhi = isochores(data);
    if (byPhi.size() < 2)
    {
        std::ostringstream os;
        os << data.source << ": " << label << ": a single volume fraction (phi = " << byPhi.begin()->first
           << "); the phiC separatrix needs isochores on both sides of phiC";
        throw FitDataError(os.str());
    }

    SeparatrixEstimate estimate;
    estimate.mu = mu;
    bool anyInertial = false, anyQuasiStatic = false;
    estimate.highestInertialPhi = 0.0;
    estimate.lowestQuasiStaticPhi = 1.0;
    for (const auto& [phi, rows] : byPhi)
    {
        if (rows.size() < 2 || rows[1].gammaHat <= rows[0].gammaHat * (1.0 + 1e-9)) continue;
        const double slope = std::log(rows[1].pHat / rows[0].pHat) / std::log(rows[1].gammaHat / rows[0].gammaHat);
        if (slope > fixed.exponentInt)
        {
            anyInertial = true;
            estimate.highestInertialPhi = std::max(estimate.highestInertialPhi, phi);
        }
        else
        {
            anyQuasiStatic = true;
            estimate.lowestQuasiStaticPhi = std::min(estimate.lowestQuasiStaticPhi, phi);
        }
    }
    if (!anyInertial || !anyQuasiStatic)
    {
        std::ostringstream os;
        os << data.source << ": " << label << ": no isochore (two or more shear rates) on the "
           << (anyInertial ? "quasi-static side (pressure growing slower than gammaHat^1/2; states above phiC)"
                           : "inertial side (pressure growing faster than gammaHat^1/2; states below phiC)")
           << " among phi = " << byPhi.begin()->first << " .. " << byPhi.rbegin()->first
           << "; phiC is interpolated between the two sides";
        throw FitDataError(os.str());
    }

    // Initial guess: middle of the bracket, coefficients from the lowest-rate states.
    const double phiC0 = 0.5 * (estimate.highestInertialPhi + estimate.lowestQuasiStaticPhi);
    std::vector<double> alphaQS0, alphaInert0;
    for (const auto& [phi, rows] : byPhi)
    {
        const StateRow& low = rows.front();
        if (phi > phiC0) alphaQS0.push_back(low.pHat / std::pow(phi - phiC0, fixed.exponentQS));
        if (phi < phiC0) alphaInert0.push_back(low.pHat * std::pow(phiC0 - phi, fixed.exponentInert) / (low.gammaHat * low.gammaHat));
    }

    LeastSquaresProblem problem;
    problem.names = {"phiC", "alphaQS", "alphaInert", "alphaInt"};
    problem.initial.resize(4);
    problem.initial << phiC0, alphaQS0.empty() ? fixed.alphaQS : median(alphaQS0),
        alphaInert0.empty() ? fixed.alphaInert : median(alphaInert0), fixed.alphaInt;
    problem.positive = {true, true, true, true};
    problem.residuals = [&](const Eigen::VectorXd& x) {
        ModelConstants c = fixed;
        c.phiC = x[0];
        c.alphaQS = x[1];
        c.alphaInert = x[2];
        c.alphaInt = x[3];
        Eigen::VectorXd r(data.rows.size());
        for (std::size_t i = 0; i < data.rows.size(); ++i)
        {
            const StateRow& row = data.rows[i];
            r[i] = std::log(row.pHat) - std::log(blendedPressure(row.phi, row.gammaHat, c));
        }
        return r;
    };
    estimate.fit = levenbergMarquardt(problem);
    estimate.phiC = estimate.fit.value("phiC");
    estimate.standardError = estimate.fit.standardError("phiC");
    estimate.insideBracket = estimate.phiC >= estimate.highestInertialPhi && estimate.phiC <= estimate.lowestQuasiStaticPhi;
    return estimate;
}

FluctuationPeakEstimate fluctuationPeakPhiC(const DataSet& oneFriction)
{
    const DataSet data = filtered(oneFriction, [](const StateRow& r) { return std::isfinite(r.sigmaPOverP) && r.sigmaPOverP > 0.0; });
    const double mu = oneFriction.rows.empty() ? 0.0 : oneFriction.rows.front().mu;
    const std::string where = oneFriction.source + ": " + frictionLabel(mu) + ": sigma_p/p peak: ";
    if (data.rows.empty()) throw FitDataError(where + "no state with a measured sigmaPOverP > 0");

    // The lowest rate with four or more volume fractions.
    const std::vector<double> rates = distinctValues(data, &StateRow::gammaHat, 1e-6);
    for (double rate : rates)
    {
        const DataSet atRate = filtered(data, [&](const StateRow& r) { return std::fabs(r.gammaHat - rate) <= 1e-6 * rate; });
        auto byPhi = isochores(atRate);
        if (byPhi.size() < 4) continue;

        std::vector<double> phi, value;
        for (const auto& [p, rows] : byPhi)
        {
            phi.push_back(p);
            double sum = 0.0;
            for (const StateRow& r : rows) sum += r.sigmaPOverP;
            value.push_back(sum / rows.size());
        }
        const int n = static_cast<int>(phi.size());
        const int peak = static_cast<int>(std::max_element(value.begin(), value.end()) - value.begin());
        if (peak == 0 || peak == n - 1)
        {
            std::ostringstream os;
            os << where << "the largest value is at the end of the phi range (phi = " << phi[peak] << ", gammaHat = " << rate
               << "): no interior peak; add states beyond it";
            throw FitDataError(os.str());
        }
        int first = std::max(0, peak - 2), last = std::min(n - 1, peak + 2);
        while (last - first + 1 < 4) (first > 0 ? --first : ++last);

        const double centre = phi[peak];
        LeastSquaresProblem problem;
        problem.names = {"a", "b", "c"};
        problem.initial = Eigen::Vector3d(std::log(value[peak]), 0.0, -1.0);
        problem.positive = {false, false, false};
        problem.residuals = [&](const Eigen::VectorXd& x) {
            Eigen::VectorXd r(last - first + 1);
            for (int i = first; i <= last; ++i)
            {
                const double dx = phi[i] - centre;
                r[i - first] = std::log(value[i]) - (x[0] + x[1] * dx + x[2] * dx * dx);
            }
            return r;
        };
        const LeastSquaresResult fit = levenbergMarquardt(problem);
        const double b = fit.values[1], c = fit.values[2];
        if (!(c < 0.0)) throw FitDataError(where + "ln(sigma_p/p) near its largest value is not concave: no peak to locate");

        FluctuationPeakEstimate estimate;
        estimate.mu = mu;
        estimate.gammaHat = rate;
        estimate.points = last - first + 1;
        estimate.phiPeak = centre - b / (2.0 * c);
        // Gradient of the vertex -b/(2c) with respect to (a, b, c).
        const Eigen::Vector3d gradient(0.0, -1.0 / (2.0 * c), b / (2.0 * c * c));
        estimate.standardError = std::sqrt(gradient.dot(fit.covariance * gradient));
        return estimate;
    }
    throw FitDataError(where + "no shear rate with sigmaPOverP at four or more volume fractions");
}

}  // namespace granular::fit
