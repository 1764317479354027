// layerFlowProfile: the steady velocity profile of a granular layer (plane
// shear cell, inclined chute or body-force driven channel) obtained by
// integrating the core's law; the reference the OpenFOAM cases are checked
// against.
#include "layerFlow.hpp"
#include "nonLocalChute.hpp"

#include "dimensionlessGroups.hpp"
#include "invalidParameter.hpp"
#include "localRheology.hpp"
#include "pressureLaw.hpp"
#include "stressRatioLaw.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

using namespace granular;

// Runs check(); an InvalidParameter it throws is named by its command-line
// option (names: the core's entry name -> the option), so that a bad value is
// named as the user typed it.
template <class Check>
static void namedByOption(Check check, std::initializer_list<std::pair<std::string, std::string>> names)
{
    try
    {
        check();
    }
    catch (const InvalidParameter& e)
    {
        for (const auto& n : names)
            if (e.name() == n.first) throw InvalidParameter(n.second, e.value(), e.allowedRange());
        throw;
    }
}

// The rate weakening of --weakening and --weakening-inertial-number, checked.
static RateWeakening validatedWeakening(double excess, double inertialNumber)
{
    const RateWeakening weakening{excess, inertialNumber};
    namedByOption([&] { validate(weakening); },
                  {{"weakening", "--weakening"}, {"weakeningInertialNumber", "--weakening-inertial-number"}});
    return weakening;
}

// The flow-dependent amplitude of --resting-amplitude, --amplitude-inertial-number and --amplitude-stress,
// checked likewise.
static FlowDependentAmplitude validatedDependence(double resting, double inertialNumber, double stress,
                                                  const NonLocalConstants& nonLocal)
{
    const FlowDependentAmplitude dependence{resting, inertialNumber, stress};
    namedByOption([&] { validate(dependence, nonLocal); },
                  {{"restingAmplitude", "--resting-amplitude"},
                   {"amplitudeInertialNumber", "--amplitude-inertial-number"},
                   {"amplitudeStress", "--amplitude-stress"}, {"amplitude", "--amplitude"}});
    return dependence;
}

int main(int argc, char** argv)
{
    CLI::App app{"Steady velocity profile of a granular layer from the Chialvo-Sun-Sundaresan law.\n"
                 "Writes CSV (z [m], u [m/s], gammaDot [1/s], I, p [Pa], eta) to stdout."};
    app.require_subcommand(1);

    Material material{1e-3, 2500.0, 7e7};
    double mu = 0.5;
    bool softness = true;
    std::map<std::string, double> overrides;
    int points = 4001;
    double rho = 1500.0, gravity = 9.81, height = 0.02;
    app.add_option("--d", material.diameter, "particle diameter [m]")->capture_default_str();
    app.add_option("--rhoS", material.solidDensity, "solid density [kg/m3]")->capture_default_str();
    app.add_option("--k", material.stiffness, "contact stiffness [N/m]")->capture_default_str();
    app.add_option("--mu", mu, "friction coefficient: constants of Tables I, II, in [0, 1]")->capture_default_str();
    app.add_option("--set", overrides, "override a model constant, e.g. --set phiC,0.58 or --set phiC,0.58,etaS,0.38 (entry names of ModelConstants)")
        ->delimiter(',');
    app.add_option("--softness", softness, "include eta_soft (false: hard-particle law)")->capture_default_str();
    std::string form = "wellPosed";
    app.add_option("--regularisation", form, "the law's form, as the OpenFOAM model's entry: wellPosed or paper")
        ->check(CLI::IsMember({"wellPosed", "paper"}))
        ->capture_default_str();
    app.add_option("--rho", rho, "bulk density [kg/m3]")->capture_default_str();
    app.add_option("--gravity", gravity, "gravitational acceleration [m/s2]")->capture_default_str();
    app.add_option("--height", height, "layer height [m]")->capture_default_str();
    app.add_option("--points", points, "points across the layer")->capture_default_str();
    double nuMax = std::numeric_limits<double>::infinity();
    app.add_option("--nu-max", nuMax,
                   "the OpenFOAM model's viscosity cap nuMax [m2/s], > 0: the profile of the capped law, which "
                   "shears at tau/(rho nuMax) where the law's viscosity exceeds it (default: no cap)");
    std::string capForm = "hard";
    app.add_option("--cap-form", capForm,
                   "how the cap joins the law, as the OpenFOAM model's capForm entry: hard (nu = min(nu_law, nuMax)) "
                   "or harmonic (nu = 1/(1/nu_law + 1/nuMax))")
        ->check(CLI::IsMember({"hard", "harmonic"}))
        ->capture_default_str();
    ContinuumPressure continuumPressure;
    app.add_option("--normal-stress-ratio", continuumPressure.normalStressRatio,
                   "the OpenFOAM model's normalStressRatio r = sigma_gradient / p_mean in (0.5, 2]: p (the chute's "
                   "sigma_zz; --p of 'law') is the gradient-direction normal stress and the law is evaluated at "
                   "p_mean = p / r (1: p is the mean pressure, the paper's)")
        ->capture_default_str();

    CLI::App* cell = app.add_subcommand("shear-cell", "plane shear cell: fixed bottom, moving top plate under load");
    double topPressure = 500.0, topVelocity = 0.5;
    cell->add_option("--top-pressure", topPressure, "pressure at the top plate [Pa]")->capture_default_str();
    cell->add_option("--top-velocity", topVelocity, "top plate velocity [m/s]")->capture_default_str();

    CLI::App* incline = app.add_subcommand("chute", "layer on a rough incline with a free surface");
    double angleDegrees = 25.0;
    incline->add_option("--angle", angleDegrees, "inclination [degrees]")->capture_default_str();

    CLI::App* duct = app.add_subcommand("channel",
                                        "plane channel between fixed walls (--height: width H), driven by a body force "
                                        "at uniform pressure; the half 0 <= z <= H/2, wall at z = 0");
    double channelPressure = 1000.0, acceleration = 76.4;
    duct->add_option("--pressure", channelPressure, "uniform pressure p0 [Pa]")->capture_default_str();
    duct->add_option("--acceleration", acceleration, "body force per unit mass along the walls [m/s2]")
        ->capture_default_str();

    CLI::App* pointwise = app.add_subcommand(
        "law", "the local law at given states (no layer): for each pair of --p [Pa] and --gamma-dot [1/s] "
               "writes p, gammaDot, pHat, gammaHat, I, phi (the inverse pressure law), eta(I, gammaHat); "
               "a comment line gives eta(I -> 0) = etaS and eta(I -> inf) = etaS + alpha1");
    std::vector<double> pointPressures, pointRates;
    pointwise->add_option("--p", pointPressures, "pressures [Pa], > 0 (comma separated)")->delimiter(',')->required();
    pointwise->add_option("--gamma-dot", pointRates, "shear rates [1/s], >= 0 (comma separated)")
        ->delimiter(',')
        ->required();
    std::vector<double> pointStressRatios;
    pointwise->add_option("--stress-ratio", pointStressRatios,
                          "also the local fluidity g_loc = gammaDot_loc/mu [1/s] of the non-local law at these stress "
                          "ratios mu = |tau|/p_mean and the --p values (extra columns mu, gLoc; comma separated)")
        ->delimiter(',');

    CLI::App* nonLocal = app.add_subcommand(
        "non-local-chute",
        "layer on a rough incline with the non-local (granular fluidity) law: steady profile (CSV as chute, plus "
        "g and g_loc [1/s]), or with --duration the fluidity's evolution at the layer's steady stresses "
        "(CSV t [s], u_s [m/s], g_max [1/s])");
    double nonLocalAngle = 25.0, amplitude = 0.5, timeScale = 1.0, duration = 0.0;
    int steps = 1000;
    std::string baseFluidity = "zero", start = "local";
    double baseLength = 0.0;
    nonLocal->add_option("--angle", nonLocalAngle, "inclination [degrees]")->capture_default_str();
    nonLocal->add_option("--amplitude", amplitude, "non-local amplitude A, [0, 10] (0: the local law)")
        ->capture_default_str();
    nonLocal->add_option("--base-fluidity", baseFluidity,
                         "fluidity at the base: zero (rough base, a sink of fluidity), zeroGradient, or robin "
                         "(g = l_b dg/dz, l_b = --base-length d: a partial sink)")
        ->check(CLI::IsMember({"zero", "zeroGradient", "robin"}))
        ->capture_default_str();
    nonLocal->add_option("--base-length", baseLength,
                         "l_b/d of --base-fluidity robin, (0, inf] grain diameters (0 only without robin)")
        ->capture_default_str();
    nonLocal->add_option("--duration", duration, "evolve for this time [s] instead of the steady solve (0: steady)")
        ->capture_default_str();
    nonLocal->add_option("--time-scale", timeScale, "t0 of the fluidity equation [s], > 0")->capture_default_str();
    nonLocal->add_option("--steps", steps, "implicit time steps over --duration, >= 1")->capture_default_str();
    nonLocal->add_option("--start", start,
                         "initial fluidity of --duration: local (g_loc) or perturbation (1e-3 max g_loc sin(pi z/2h))")
        ->check(CLI::IsMember({"local", "perturbation"}))
        ->capture_default_str();

    double weakening = 0.0, weakeningI = 1.0, restingA = 0.0, amplitudeI = 1.0, amplitudeStress = 0.0;
    for (CLI::App* sub : {nonLocal})
    {
        sub->add_option("--weakening", weakening,
                        "rate weakening of the fluidity law near rest, Delta = mu_start - mu_s in [0, 1] (0: off): "
                        "etaG = max(eta, mu_s) + Delta exp(-I / I_w)")
            ->capture_default_str();
        sub->add_option("--weakening-inertial-number", weakeningI, "I_w of --weakening, (0, 1]")
            ->capture_default_str();
        sub->add_option("--resting-amplitude", restingA,
                        "flow-dependent amplitude: A_rest in [A, 10] (0: off), D = d^2 (A^2 + (A_rest^2 - A^2) "
                        "exp(-I_g / I_A)), I_g the fluidity's inertial number")
            ->capture_default_str();
        sub->add_option("--amplitude-inertial-number", amplitudeI, "I_A of --resting-amplitude, (0, 1]")
            ->capture_default_str();
        sub->add_option("--amplitude-stress", amplitudeStress,
                        "sigma_A [Pa] of --resting-amplitude, >= 0: exp(-I_g p / sigma_A) in place of "
                        "exp(-I_g / I_A) (0: by I_A)")
            ->capture_default_str();
    }

    CLI::App* stopping = app.add_subcommand(
        "stopping", "the non-local law's stopping height of a layer on a rough base (g = l_b dg/dz there, g = 0 "
                    "by default): h_stop [m] at each --angle, and the stopping angle at each --layer-height");
    double stoppingAmplitude = 0.5, stoppingBaseLength = 0.0;
    std::vector<double> stoppingAngles, stoppingHeights;
    stopping->add_option("--amplitude", stoppingAmplitude, "non-local amplitude A, [0, 10]")->capture_default_str();
    stopping->add_option("--base-length", stoppingBaseLength,
                         "l_b/d of the base condition g = l_b dg/dz, [0, inf] grain diameters (0: g = 0; inf: zero "
                         "gradient)")
        ->capture_default_str();
    stopping->add_option("--angle", stoppingAngles, "inclinations [degrees] (comma separated)")->delimiter(',');
    stopping->add_option("--weakening", weakening,
                         "rate weakening, as non-local-chute's: then h_stop is the saddle-node of the flowing branch "
                         "(bisection of 1-D layers of --points nodes at --rho, --gravity), and hStart the linear "
                         "threshold")
        ->capture_default_str();
    stopping->add_option("--weakening-inertial-number", weakeningI, "I_w of --weakening, (0, 1]")->capture_default_str();
    stopping->add_option("--resting-amplitude", restingA,
                         "flow-dependent amplitude, as non-local-chute's: then h_stop is the saddle-node of the "
                         "flowing branch, as with --weakening, and hStart the linear threshold at A_rest")
        ->capture_default_str();
    stopping->add_option("--amplitude-inertial-number", amplitudeI, "I_A of --resting-amplitude, (0, 1]")
        ->capture_default_str();
    stopping->add_option("--amplitude-stress", amplitudeStress,
                         "sigma_A [Pa] of --resting-amplitude, as non-local-chute's")
        ->capture_default_str();
    double searchLower = 0.5, searchUpper = 80.0, searchTolerance = 1e-3;
    stopping->add_option("--search-lower", searchLower, "with --weakening: lowest h_stop searched [d], > 0")
        ->capture_default_str();
    stopping->add_option("--search-upper", searchUpper, "with --weakening: highest h_stop searched [d]")
        ->capture_default_str();
    stopping->add_option("--search-tolerance", searchTolerance, "with --weakening: relative tolerance of h_stop")
        ->capture_default_str();
    stopping->add_option("--layer-height", stoppingHeights, "layer heights [m], > 0 (comma separated)")
        ->delimiter(',');

    CLI11_PARSE(app, argc, argv);

    try
    {
        validate(material);
        if (!(nuMax > 0.0)) throw InvalidParameter("--nu-max", nuMax, "(0, inf)");
        validate(continuumPressure);
        ModelConstants constants = tableII(mu);
        for (const auto& entry : overrides)
        {
            double* member = constantByName(constants, entry.first.c_str());
            if (!member) throw InvalidParameter("--set " + entry.first, entry.second, "names of ModelConstants");
            *member = entry.second;
        }
        if (!softness) constants.alpha2 = 0.0;
        validate(constants);
        WellPosedForm wellPosedLaw{};
        const WellPosedForm* wellPosed = nullptr;
        if (form == "wellPosed")
        {
            wellPosedLaw = wellPosedForm(constants);
            wellPosed = &wellPosedLaw;
        }

        if (*pointwise)
        {
            if (pointPressures.size() != pointRates.size())
                throw InvalidParameter("--gamma-dot (number of values)", double(pointRates.size()),
                                       "as many values as --p");
            std::printf("# etaS = %.12g, etaS + alpha1 = %.12g\n", constants.etaS, constants.etaS + constants.alpha1);
            const bool fluidity = !pointStressRatios.empty();
            if (fluidity && pointStressRatios.size() != pointPressures.size())
                throw InvalidParameter("--stress-ratio (number of values)", double(pointStressRatios.size()),
                                       "as many values as --p");
            std::printf(fluidity ? "p,gammaDot,pHat,gammaHat,I,phi,eta,mu,gLoc\n" : "p,gammaDot,pHat,gammaHat,I,phi,eta\n");
            for (std::size_t i = 0; i < pointPressures.size(); ++i)
            {
                if (!(pointPressures[i] > 0.0)) throw InvalidParameter("--p", pointPressures[i], "> 0");
                if (!(pointRates[i] >= 0.0)) throw InvalidParameter("--gamma-dot", pointRates[i], ">= 0");
                const double pMean = meanPressure(pointPressures[i], continuumPressure);
                const double pHat = dimensionlessPressure(pMean, material);
                const double gammaHat = dimensionlessShearRate(pointRates[i], material);
                const double I = inertialNumber(pointRates[i], pMean, material);
                std::printf("%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g", pointPressures[i], pointRates[i], pHat,
                            gammaHat, I, volumeFraction(pHat, gammaHat, constants),
                            stressRatio(I, gammaHat, constants));
                if (fluidity)
                    std::printf(",%.12g,%.12g", pointStressRatios[i],
                                localFluidity(pointStressRatios[i], pointPressures[i], material, constants, wellPosed,
                                              continuumPressure));
                std::printf("\n");
            }
            return 0;
        }

        if ((*nonLocal || *stopping) && std::isfinite(nuMax))
            throw InvalidParameter("--nu-max", nuMax, "inf with non-local-chute and stopping (no cap is modelled)");
        if (*stopping)
        {
            layerFlow::NonLocalChute layer{height, 0.0, gravity, rho, {stoppingAmplitude}, continuumPressure};
            validate(layer.nonLocal);
            try
            {
                validateBaseLength(stoppingBaseLength);
            }
            catch (const InvalidParameter& e)
            {
                throw InvalidParameter("--base-length", e.value(), e.allowedRange());
            }
            if (stoppingBaseLength > 0.0)
            {
                layer.base = layerFlow::BaseFluidity::robin;
                layer.baseLength = stoppingBaseLength;
            }
            std::printf("# mu_s = %.12g, A = %.12g, d = %.12g m, normalStressRatio = %.12g (mu = r tan theta), "
                        "base g = l_b dg/dz with l_b = %.12g d\n",
                        nonLocalYieldRatio(constants), stoppingAmplitude, material.diameter,
                        continuumPressure.normalStressRatio, stoppingBaseLength);
            layer.weakening = validatedWeakening(weakening, weakeningI);
            layer.amplitudeDependence = validatedDependence(restingA, amplitudeI, amplitudeStress, layer.nonLocal);
            if (layerFlow::chuteIsBistable(layer))
            {
                if (!stoppingHeights.empty())
                    throw InvalidParameter("--layer-height", stoppingHeights.front(),
                                           "not with --weakening or --resting-amplitude (no stopping angle computed)");
                requirePositive("--search-lower", searchLower);
                if (!(searchUpper > searchLower))
                    throw InvalidParameter("--search-upper", searchUpper, "(--search-lower, inf)");
                requirePositive("--search-tolerance", searchTolerance);
                std::printf("# rate weakening Delta = %.12g, I_w = %.12g; resting amplitude %.12g (0: off), I_A = "
                            "%.12g, sigma_A = %.12g Pa (0: by I_A): hStop = saddle-node of the flowing branch (%d "
                            "nodes), hStart = linear threshold at mu_s + Delta and A_rest\n",
                            weakening, weakeningI, restingA, amplitudeI, amplitudeStress, points);
                std::printf("theta,hStop,hStart\n");
                for (double angle : stoppingAngles)
                {
                    requireInRange("--angle", angle, 0.0, 90.0);
                    layer.angle = angle * M_PI / 180.0;
                    const double hs = layerFlow::nonLocalChuteStoppingHeight(
                        layer, points, material, constants, wellPosed, searchLower * material.diameter,
                        searchUpper * material.diameter, searchTolerance);
                    std::printf("%.12g,%.12g,%.12g\n", angle, hs,
                                layerFlow::chuteStartingHeight(layer, material, constants));
                }
                std::printf("height,thetaStop\n");
                return 0;
            }
            std::printf("theta,hStop\n");
            for (double angle : stoppingAngles)
            {
                layer.angle = angle * M_PI / 180.0;
                requireInRange("--angle", angle, 0.0, 90.0);
                std::printf("%.12g,%.12g\n", angle, layerFlow::chuteStoppingHeight(layer, material, constants));
            }
            std::printf("height,thetaStop\n");
            for (double h : stoppingHeights)
            {
                requirePositive("--layer-height", h);
                layer.height = h;
                std::printf("%.12g,%.12g\n", h,
                            layerFlow::chuteStoppingAngle(layer, material, constants) * 180.0 / M_PI);
            }
            return 0;
        }
        if (*nonLocal)
        {
            layerFlow::NonLocalChute layer{height, nonLocalAngle * M_PI / 180.0, gravity, rho, {amplitude},
                                           continuumPressure,
                                           baseFluidity == "zero"   ? layerFlow::BaseFluidity::zero
                                           : baseFluidity == "robin" ? layerFlow::BaseFluidity::robin
                                                                     : layerFlow::BaseFluidity::zeroGradient,
                                           baseLength};
            if (layer.base == layerFlow::BaseFluidity::robin ? !(baseLength > 0.0) : baseLength != 0.0)
                throw InvalidParameter("--base-length", baseLength,
                                       "(0, inf] grain diameters with --base-fluidity robin, else not given");
            layer.weakening = validatedWeakening(weakening, weakeningI);
            layer.amplitudeDependence = validatedDependence(restingA, amplitudeI, amplitudeStress, layer.nonLocal);
            if (layerFlow::chuteIsBistable(layer))
                std::printf("# rate weakening Delta = %.12g, I_w = %.12g; resting amplitude %.12g (0: off), I_A = "
                            "%.12g, sigma_A = %.12g Pa (0: by I_A): h_start = %.12g m (the h_stop below is the linear "
                            "threshold at mu_s and A; the branch's own: layerFlowProfile stopping with the same "
                            "options)\n",
                            weakening, weakeningI, restingA, amplitudeI, amplitudeStress,
                            layerFlow::chuteStartingHeight(layer, material, constants));
            const double hStop = layerFlow::chuteStoppingHeight(layer, material, constants);
            std::printf("# mu = r tan theta = %.12g, mu_s = %.12g, h_stop = %.12g m (base fluidity %s",
                        layerFlow::chuteStressRatio(layer), nonLocalYieldRatio(constants), hStop,
                        baseFluidity.c_str());
            if (layer.base == layerFlow::BaseFluidity::robin) std::printf(", l_b = %.12g d", baseLength);
            std::printf(")\n");
            if (duration > 0.0)
            {
                const layerFlow::NonLocalProfile local = layerFlow::nonLocalChute(
                    {height, layer.angle, gravity, rho, {0.0}, continuumPressure}, points, material, constants,
                    wellPosed);
                std::vector<double> initial = local.fluidity;
                if (start == "perturbation")
                {
                    const double top = *std::max_element(initial.begin(), initial.end());
                    for (int i = 0; i < points; ++i) initial[i] = 1e-3 * top * std::sin(0.5 * M_PI * i / (points - 1));
                }
                const layerFlow::FluidityEvolution e = layerFlow::evolveNonLocalChute(
                    layer, initial, timeScale, duration, steps, material, constants, wellPosed);
                std::printf("t,surfaceVelocity,maximumFluidity\n");
                for (std::size_t i = 0; i < e.time.size(); ++i)
                    std::printf("%.12g,%.12g,%.12g\n", e.time[i], e.surfaceVelocity[i], e.maximumFluidity[i]);
                return 0;
            }
            const layerFlow::NonLocalProfile nl = layerFlow::nonLocalChute(layer, points, material, constants, wellPosed);
            const layerFlow::Profile localProfile = layerFlow::chute({height, layer.angle, gravity, rho, nuMax, continuumPressure},
                                                          points, material, constants, wellPosed);
            std::printf("# surface velocity %.12g m/s (local law: %.12g m/s), %s, %d iterations\n",
                        nl.profile.velocity.back(), localProfile.velocity.back(),
                        nl.flowing ? "flowing" : "at rest (h < h_stop)", nl.iterations);
            std::printf("z,u,gammaDot,I,p,eta,g,gLoc\n");
            const layerFlow::Profile& p = nl.profile;
            for (std::size_t i = 0; i < p.z.size(); ++i)
                std::printf("%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", p.z[i], p.velocity[i],
                            p.shearRate[i], p.inertialNumber[i], p.pressure[i], p.stressRatio[i], nl.fluidity[i],
                            nl.localFluidity[i]);
            return 0;
        }

        const CapForm cap = capForm == "harmonic" ? CapForm::harmonic : CapForm::hard;
        layerFlow::Profile profile;
        if (*cell)
            profile = layerFlow::shearCell({height, topPressure, topVelocity, gravity, rho, nuMax, continuumPressure, cap}, points, material, constants,
                                           wellPosed);
        else if (*duct)
            profile = layerFlow::channel({height, channelPressure, acceleration, rho, nuMax, continuumPressure, cap}, points, material, constants,
                                         wellPosed);
        else
            profile = layerFlow::chute({height, angleDegrees * M_PI / 180.0, gravity, rho, nuMax, continuumPressure, cap}, points, material, constants,
                                       wellPosed);

        std::printf("# shear stress at the top tau = %.12g Pa\n", profile.shearStressTop);
        if (std::isfinite(nuMax)) std::printf("# viscosity capped at nuMax = %.12g m2/s (%s)\n", nuMax, capForm.c_str());
        if (continuumPressure.normalStressRatio != 1.0)
            std::printf("# p is the gradient-direction normal stress: the law at p_mean = p / %.12g "
                        "(I and eta = tau / p_mean)\n", continuumPressure.normalStressRatio);
        std::printf("z,u,gammaDot,I,p,eta\n");
        for (std::size_t i = 0; i < profile.z.size(); ++i)
        {
            std::printf("%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", profile.z[i], profile.velocity[i],
                        profile.shearRate[i], profile.inertialNumber[i], profile.pressure[i],
                        profile.stressRatio[i]);
        }
    }
    catch (const std::exception& e)
    {
        std::cerr << "layerFlowProfile: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
