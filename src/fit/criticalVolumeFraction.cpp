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
// Exponent m = d ln pHat / d ln gammaHat of an isochore (rows sorted by
// gammaHat) between its two lowest rates, with the error propagated from
// pHatErr (5 % where missing); false without two distinct rates.
bool lowRateExponent(const std::vector<StateRow>& rows, double& slope, double& error)
{
    if (rows.size() < 2 || rows[1].gammaHat <= rows[0].gammaHat * (1.0 + 1e-9)) return false;
    const double span = std::log(rows[1].gammaHat / rows[0].gammaHat);
    const auto relative = [](const StateRow& r) { return r.pHatErr > 0.0 ? r.pHatErr / r.pHat : 0.05; };
    slope = std::log(rows[1].pHat / rows[0].pHat) / span;
    error = std::hypot(relative(rows[0]), relative(rows[1])) / span;
    return true;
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
        double slope, error;
        if (!lowRateExponent(rows, slope, error)) continue;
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

    // ln pHat - ln blendedPressure with x = (alphaQS, alphaInert, alphaInt) and phiC.
    auto residuals = [&](double phiC, const Eigen::VectorXd& x) {
        ModelConstants c = fixed;
        c.phiC = phiC;
        c.alphaQS = x[0];
        c.alphaInert = x[1];
        c.alphaInt = x[2];
        Eigen::VectorXd r(data.rows.size());
        for (std::size_t i = 0; i < data.rows.size(); ++i)
        {
            const StateRow& row = data.rows[i];
            r[i] = std::log(row.pHat) - std::log(blendedPressure(row.phi, row.gammaHat, c));
        }
        return r;
    };
    auto fullFit = [&](double phiC, const Eigen::Vector3d& start) {
        LeastSquaresProblem problem;
        problem.names = {"phiC", "alphaQS", "alphaInert", "alphaInt"};
        problem.initial.resize(4);
        problem.initial << phiC, start;
        problem.positive = {true, true, true, true};
        problem.residuals = [&](const Eigen::VectorXd& x) { return residuals(x[0], x.tail<3>()); };
        return levenbergMarquardt(problem);
    };
    const Eigen::Vector3d start(alphaQS0.empty() ? fixed.alphaQS : median(alphaQS0),
                                alphaInert0.empty() ? fixed.alphaInert : median(alphaInert0), fixed.alphaInt);
    estimate.fit = fullFit(phiC0, start);

    // Profile of the residual sum of squares over phiC (the other three refitted):
    // pQS ~ (phi - phiC)^(2/3) has an infinite slope at every measured phi, so the
    // cost has cusps there; the Jacobian error is not trustworthy near one and the
    // local minimum LM finds need not be the global one.
    const double lower = estimate.highestInertialPhi - 0.01, upper = estimate.lowestQuasiStaticPhi + 0.01;
    const int points = std::max(2, static_cast<int>((upper - lower) / 5e-5));
    std::vector<double> grid, cost;
    Eigen::Vector3d warm = estimate.fit.values.tail<3>();
    for (int k = 0; k <= points; ++k)
    {
        const double phiC = lower + (upper - lower) * k / points;
        LeastSquaresProblem profile;
        profile.names = {"alphaQS", "alphaInert", "alphaInt"};
        profile.initial = warm;
        profile.positive = {true, true, true};
        profile.residuals = [&](const Eigen::VectorXd& x) { return residuals(phiC, x); };
        try
        {
            const LeastSquaresResult r = levenbergMarquardt(profile);
            warm = r.values;
            grid.push_back(phiC);
            cost.push_back(r.residualSumOfSquares);
        }
        catch (const FitDataError&)
        {
        }
    }
    if (!grid.empty())
    {
        const std::size_t best = std::min_element(cost.begin(), cost.end()) - cost.begin();
        if (cost[best] < estimate.fit.residualSumOfSquares * (1.0 - 1e-9))
        {
            estimate.fit = fullFit(grid[best], estimate.fit.values.tail<3>());
        }
        // Where the cost stays within s^2 of its minimum: the profile-likelihood 1-sigma range.
        const double threshold = *std::min_element(cost.begin(), cost.end()) + estimate.fit.residualVariance;
        std::size_t lo = best, hi = best;
        while (lo > 0 && cost[lo - 1] <= threshold) --lo;
        while (hi + 1 < cost.size() && cost[hi + 1] <= threshold) ++hi;
        estimate.profileLower = grid[lo];
        estimate.profileUpper = grid[hi];
    }
    estimate.phiC = estimate.fit.value("phiC");
    estimate.standardError = std::max(estimate.fit.standardError("phiC"), 0.5 * (estimate.profileUpper - estimate.profileLower));
    // On a cusp the curvature says nothing: the data place phiC no finer than
    // half the distance to the neighbouring isochores.
    const std::vector<double> phis = distinctValues(data, &StateRow::phi);
    for (std::size_t i = 0; i < phis.size(); ++i)
    {
        if (std::fabs(phis[i] - estimate.phiC) >= 2.5e-4) continue;
        estimate.atMeasuredPhi = true;
        const double below = i > 0 ? phis[i] - phis[i - 1] : phis[i + 1] - phis[i];
        const double above = i + 1 < phis.size() ? phis[i + 1] - phis[i] : below;
        estimate.standardError = std::max(estimate.standardError, 0.5 * std::min(below, above));
    }
    estimate.insideBracket = estimate.phiC >= estimate.highestInertialPhi && estimate.phiC <= estimate.lowestQuasiStaticPhi;
    return estimate;
}

SlopeCrossingEstimate slopeCrossingPhiC(const DataSet& oneFriction, const ModelConstants& fixed, double lowRateMax)
{
    const double exponentInt = fixed.exponentInt;
    const DataSet data = filtered(oneFriction, [&](const StateRow& r) { return r.gammaHat <= lowRateMax; });
    const double mu = oneFriction.rows.empty() ? 0.0 : oneFriction.rows.front().mu;
    const std::string where = oneFriction.source + ": " + frictionLabel(mu) + ": isochore slope crossing: ";
    requireUsablePressures(data, frictionLabel(mu));

    struct Point
    {
        double phi, slope, error;
    };
    std::vector<Point> points;
    const auto byPhi = isochores(data);
    for (const auto& [phi, rows] : byPhi)
    {
        Point p{phi, 0.0, 0.0};
        if (lowRateExponent(rows, p.slope, p.error)) points.push_back(p);
    }
    std::vector<std::size_t> straddles;  // i: m crosses 1/2 between points i and i + 1
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
    {
        if ((points[i].slope > exponentInt) != (points[i + 1].slope > exponentInt)) straddles.push_back(i);
    }
    if (straddles.empty())
    {
        std::ostringstream os;
        os << where << "the isochores' exponent between their two lowest rates does not cross " << exponentInt << " among "
           << points.size() << " isochores (phi = " << (points.empty() ? 0.0 : points.front().phi) << " .. "
           << (points.empty() ? 0.0 : points.back().phi) << "): states on both sides of phiC are needed";
        throw FitDataError(os.str());
    }
    const auto interpolate = [&](std::size_t i) {
        const Point& a = points[i];
        const Point& b = points[i + 1];
        return a.phi + (a.slope - exponentInt) / (a.slope - b.slope) * (b.phi - a.phi);
    };
    std::vector<double> at;
    for (std::size_t i : straddles) at.push_back(interpolate(i));
    const double centre = median(at);
    const std::size_t k = straddles[std::min_element(at.begin(), at.end(), [&](double x, double y) {
                                        return std::fabs(x - centre) < std::fabs(y - centre);
                                    }) - at.begin()];

    SlopeCrossingEstimate estimate;
    estimate.mu = mu;
    estimate.crossings = static_cast<int>(straddles.size());
    const Point& a = points[k];
    const Point& b = points[k + 1];
    estimate.phiBelow = a.phi;
    estimate.slopeBelow = a.slope;
    estimate.phiAbove = b.phi;
    estimate.slopeAbove = b.slope;
    // m(phi) is far from linear between the two (flat just below phiC, steep
    // just above), so the crossing is located with the blended law's own shape,
    // fitted to the two lowest rates of the two isochores on each side only
    // (the far isochores, where the law's form fits worse, do not pull it).
    const double phiFirst = points[k > 0 ? k - 1 : k].phi;
    const double phiLast = points[std::min(k + 2, points.size() - 1)].phi;
    DataSet local;
    local.source = data.source;
    for (const auto& [phi, rows] : byPhi)
    {
        if (phi < phiFirst - 1e-9 || phi > phiLast + 1e-9) continue;
        for (const StateRow& r : rows)
            if (rows.size() < 2 || r.gammaHat <= rows[1].gammaHat * (1.0 + 1e-9)) local.rows.push_back(r);
    }
    estimate.phiC = interpolate(k);
    estimate.method = "linear interpolation";
    try
    {
        if (local.rows.size() > 4)
        {
            const SeparatrixEstimate fit = separatrixPhiC(local, fixed);
            if (fit.phiC > a.phi && fit.phiC < b.phi)
            {
                estimate.phiC = fit.phiC;
                estimate.standardError = fit.standardError;
                estimate.method = "local blend fit";
            }
        }
    }
    catch (const FitDataError&)
    {
    }
    if (estimate.method == "linear interpolation")
    {
        // Nothing better than the bracket: its uniform-distribution spread.
        estimate.standardError = (b.phi - a.phi) / std::sqrt(12.0);
    }
    const auto [low, high] = std::minmax_element(at.begin(), at.end());
    estimate.standardError = std::max(estimate.standardError, 0.5 * (*high - *low));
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
        if (estimate.phiPeak < phi[first] || estimate.phiPeak > phi[last])
        {
            std::ostringstream os;
            os << where << "the fitted parabola's vertex (phi = " << estimate.phiPeak << ") lies outside the states around the "
               << "maximum (phi = " << phi[first] << " .. " << phi[last] << ", gammaHat = " << rate << "): no resolved peak";
            throw FitDataError(os.str());
        }
        // Gradient of the vertex -b/(2c) with respect to (a, b, c).
        const Eigen::Vector3d gradient(0.0, -1.0 / (2.0 * c), b / (2.0 * c * c));
        estimate.standardError = std::sqrt(gradient.dot(fit.covariance * gradient));
        return estimate;
    }
    throw FitDataError(where + "no shear rate with sigmaPOverP at four or more volume fractions");
}

}  // namespace granular::fit
