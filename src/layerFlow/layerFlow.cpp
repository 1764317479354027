#include "layerFlow.hpp"

#include "dimensionlessGroups.hpp"
#include "invalidParameter.hpp"
#include "stressRatioLaw.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace granular
{
namespace layerFlow
{

namespace
{
// The shear rate at which the harmonically capped material carries tau at p:
// the core's capped stress rho gammaDot nu(gammaDot, p) equals tau. It lies
// above the hard cap's rate `atLeast` (there one branch carries tau alone and
// the series less); bisection in ln gammaDot above it.
double harmonicCapShearRate(double tau, double p, double atLeast, const Material& material,
                            const ModelConstants& constants, const WellPosedForm* wellPosed, const ViscosityCap& cap,
                            const ContinuumPressure& continuumPressure)
{
    const Regularisation series{std::numeric_limits<double>::min(), 0.0, cap.nuMax, 0.0, CapForm::harmonic};
    auto stress = [&](double gammaDot)
    {
        return cap.bulkDensity * gammaDot
             * kinematicViscosity(gammaDot, p, cap.bulkDensity, material, constants, series, wellPosed,
                                  continuumPressure);
    };
    double lower = atLeast, upper = 2.0 * atLeast;
    for (int doubling = 0; stress(upper) < tau; ++doubling)
    {
        if (doubling == 2000) throw std::domain_error("harmonic cap: no shear rate carries the stress");
        lower = upper;
        upper *= 2.0;
    }
    while (upper - lower > 1e-13 * upper)
    {
        const double middle = std::sqrt(lower * upper);
        (stress(middle) < tau ? lower : upper) = middle;
    }
    return 0.5 * (lower + upper);
}
}  // namespace

Profile integrate(const std::function<double(double)>& shearStress, const std::function<double(double)>& pressure,
                  double height, int points, const Material& material, const ModelConstants& constants,
                  const WellPosedForm* wellPosed, const ViscosityCap& cap, const ContinuumPressure& continuumPressure)
{
    requirePositive("height", height);
    validate(continuumPressure);
    if (!(cap.nuMax > 0.0)) throw InvalidParameter("nuMax", cap.nuMax, "(0, inf], inf: no cap");
    requirePositive("bulk density", cap.bulkDensity);
    if (points < 3) throw InvalidParameter("points", points, "[3, inf)");

    Profile profile;
    for (int i = 0; i < points; ++i)
    {
        const double z = height * i / (points - 1);
        const double p = pressure(z), tau = shearStress(z);
        const double pMean = meanPressure(p, continuumPressure);  // the law's pressure
        double gammaDot = 0.0, I = 0.0;
        if (p > 0.0 && tau > 0.0)
        {
            const InertialNumberSolution s =
                solveInertialNumber(tau / pMean, dimensionlessPressure(pMean, material), constants, wellPosed);
            if (std::isinf(s.inertialNumber))
            {
                std::ostringstream os;
                os << "stress ratio " << tau / pMean << " at z = " << z
                   << " exceeds the largest the law can carry: no steady flow";
                throw std::domain_error(os.str());
            }
            gammaDot = std::max(shearRateFromInertialNumber(s.inertialNumber, pMean, material),
                                tau / (cap.bulkDensity * cap.nuMax));
            if (cap.form == CapForm::harmonic && std::isfinite(cap.nuMax))
                gammaDot = harmonicCapShearRate(tau, p, gammaDot, material, constants, wellPosed, cap,
                                                continuumPressure);
            I = inertialNumber(gammaDot, pMean, material);
        }
        profile.z.push_back(z);
        profile.pressure.push_back(p);
        profile.stressRatio.push_back(p > 0.0 ? tau / pMean : 0.0);
        profile.inertialNumber.push_back(I);
        profile.shearRate.push_back(gammaDot);
    }
    // Trapezoidal rule from the fixed bottom.
    profile.velocity.assign(points, 0.0);
    for (int i = 1; i < points; ++i)
    {
        profile.velocity[i] = profile.velocity[i - 1]
            + 0.5 * (profile.shearRate[i] + profile.shearRate[i - 1]) * (profile.z[i] - profile.z[i - 1]);
    }
    profile.shearStressTop = shearStress(height);
    return profile;
}

Profile shearCell(const ShearCell& cell, int points, const Material& material, const ModelConstants& constants,
                  const WellPosedForm* wellPosed)
{
    requirePositive("bulk density", cell.bulkDensity);
    requirePositive("top pressure", cell.topPressure);
    requirePositive("top velocity", cell.topVelocity);
    requireNonNegative("gravity", cell.gravity);
    auto pressure = [&](double z) { return cell.topPressure + cell.bulkDensity * cell.gravity * (cell.height - z); };

    // u(height) grows with tau; bisect between rest and the largest tau the
    // law carries at the top, where the least pressure is.
    double lower = 0.0, upper = etaHard(std::numeric_limits<double>::infinity(), constants)
                                * meanPressure(cell.topPressure, cell.continuumPressure);
    Profile last;  // the profile of the last tau that the law could carry
    for (int iteration = 0; iteration < 200 && upper - lower > 1e-13 * upper; ++iteration)
    {
        const double tau = 0.5 * (lower + upper);
        try
        {
            Profile p = integrate([tau](double) { return tau; }, pressure, cell.height, points, material,
                                  constants, wellPosed, {cell.nuMax, cell.bulkDensity, cell.capForm}, cell.continuumPressure);
            (p.velocity.back() < cell.topVelocity ? lower : upper) = tau;
            last = std::move(p);
        }
        catch (const std::domain_error&)
        {
            upper = tau;
        }
    }
    if (last.z.empty() || std::fabs(last.velocity.back() - cell.topVelocity) > 1e-6 * cell.topVelocity)
    {
        throw std::domain_error("shear cell: the law cannot carry the top velocity at this top pressure");
    }
    return last;
}

Profile chute(const Chute& chute, int points, const Material& material, const ModelConstants& constants,
              const WellPosedForm* wellPosed)
{
    requireInRange("angle", chute.angle, 0.0, 0.5 * M_PI);
    requirePositive("gravity", chute.gravity);
    requirePositive("bulk density", chute.bulkDensity);
    const double weight = chute.bulkDensity * chute.gravity;
    return integrate([&](double z) { return weight * std::sin(chute.angle) * (chute.height - z); },
                     [&](double z) { return weight * std::cos(chute.angle) * (chute.height - z); }, chute.height,
                     points, material, constants, wellPosed, {chute.nuMax, chute.bulkDensity, chute.capForm},
                     chute.continuumPressure);
}

Profile channel(const Channel& channel, int points, const Material& material, const ModelConstants& constants,
                const WellPosedForm* wellPosed)
{
    requirePositive("channel width", channel.width);
    requirePositive("pressure", channel.pressure);
    requirePositive("acceleration", channel.acceleration);
    requirePositive("bulk density", channel.bulkDensity);
    const double halfWidth = 0.5 * channel.width, force = channel.bulkDensity * channel.acceleration;
    return integrate([&](double z) { return force * (halfWidth - z); }, [&](double) { return channel.pressure; },
                     halfWidth, points, material, constants, wellPosed, {channel.nuMax, channel.bulkDensity, channel.capForm},
                     channel.continuumPressure);
}

}  // namespace layerFlow
}  // namespace granular
