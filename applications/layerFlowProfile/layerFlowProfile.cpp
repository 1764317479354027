// layerFlowProfile: the steady velocity profile of a granular layer (plane
// shear cell, inclined chute or body-force driven channel) obtained by
// integrating the core's law; the reference the OpenFOAM cases are checked
// against.
#include "layerFlow.hpp"

#include "dimensionlessGroups.hpp"
#include "invalidParameter.hpp"
#include "localRheology.hpp"
#include "pressureLaw.hpp"
#include "stressRatioLaw.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <vector>

using namespace granular;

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
            std::printf("p,gammaDot,pHat,gammaHat,I,phi,eta\n");
            for (std::size_t i = 0; i < pointPressures.size(); ++i)
            {
                if (!(pointPressures[i] > 0.0)) throw InvalidParameter("--p", pointPressures[i], "> 0");
                if (!(pointRates[i] >= 0.0)) throw InvalidParameter("--gamma-dot", pointRates[i], ">= 0");
                const double pMean = meanPressure(pointPressures[i], continuumPressure);
                const double pHat = dimensionlessPressure(pMean, material);
                const double gammaHat = dimensionlessShearRate(pointRates[i], material);
                const double I = inertialNumber(pointRates[i], pMean, material);
                std::printf("%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", pointPressures[i], pointRates[i], pHat,
                            gammaHat, I, volumeFraction(pHat, gammaHat, constants),
                            stressRatio(I, gammaHat, constants));
            }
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
