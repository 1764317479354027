// granularFit: fits every constant of the Chialvo-Sun-Sundaresan (2012) model
// to a results table of steady simple-shear states (granularSweep output) and
// writes the OpenFOAM dictionary fragment granularRheologyCoeffs, a Markdown
// report with plots, and the fit as JSON.

#include "coeffsDictionary.hpp"
#include "fitDataError.hpp"
#include "fitJson.hpp"
#include "markdownReport.hpp"
#include "resultsCsv.hpp"
#include "rheologyFit.hpp"
#include "validation.hpp"
#include "wellPosedness.hpp"

#include "invalidParameter.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace granular;
using namespace granular::fit;

namespace
{
const char* const plotNames[] = {"isochores.png", "collapse.png", "etaI.png",     "etaStar.png",
                                  "regimeMap.png", "residuals.png", "barker.png", "fluctuations.png"};

std::string utcNow()
{
    const std::time_t now = std::time(nullptr);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return b;
}

// How outputs name an input file: relative to the current directory when it
// lies below it (run from the project's root: relative to the project), so
// that committed outputs do not carry the path of the machine they were made on.
std::string displayPath(const std::string& path)
{
    std::error_code error;
    const std::filesystem::path absolute = std::filesystem::weakly_canonical(std::filesystem::absolute(path), error);
    if (error) return path;
    const std::filesystem::path relative = absolute.lexically_relative(std::filesystem::current_path());
    if (relative.empty() || *relative.begin() == "..") return path;
    return relative.generic_string();
}

// One set of states from several tables; `read` reads one and names its source.
template <class Read>
DataSet readTables(const std::vector<std::string>& paths, Read read)
{
    DataSet all;
    for (const std::string& path : paths)
    {
        const DataSet one = read(path);
        all.rows.insert(all.rows.end(), one.rows.begin(), one.rows.end());
        all.source += (all.source.empty() ? "" : ", ") + one.source;
    }
    return all;
}

DataSet readAll(const std::vector<std::string>& paths)
{
    return readTables(paths, [](const std::string& path) {
        DataSet one = readResultsFile(path);
        one.source = displayPath(path);
        return one;
    });
}

double chooseFriction(const DataSet& data, double requested)
{
    const std::vector<double> mus = frictions(data);
    if (std::isfinite(requested)) return requested;
    if (mus.size() == 1) return mus.front();
    std::ostringstream os;
    os << "the table has " << mus.size() << " friction coefficients; say with --mu which one the dictionary is for";
    throw FitDataError(os.str());
}

std::string formatMu(double mu)
{
    std::ostringstream os;
    os << mu;
    return os.str();
}

// Errors in a file given to an option name the option.
DataSet readForOption(const std::string& option, const std::string& path)
{
    if (!std::filesystem::is_regular_file(path)) throw FitDataError(option + ": " + path + " is not a file");
    try
    {
        DataSet data = readResultsFile(path);
        data.source = displayPath(path);
        return data;
    }
    catch (const std::exception& e)
    {
        throw FitDataError(option + ": " + e.what());
    }
}

ModelConstants readCoeffs(const std::string& path)
{
    if (!std::filesystem::is_regular_file(path)) throw FitDataError("--coeffs: " + path + " is not a file");
    try
    {
        std::ifstream in(path);
        const ModelConstants c = constantsFromDictionary(parseCoeffsDictionary(in, path), path);
        validate(c);
        return c;
    }
    catch (const std::exception& e)
    {
        throw FitDataError(std::string("--coeffs: ") + e.what());
    }
}

void writeText(const std::filesystem::path& path, const std::string& text)
{
    std::ofstream out(path);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path.string());
}
}  // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> inputs;
    std::string outputDir = "granularFit";
    std::string python = "/usr/bin/python3";
    double reportMu = std::nan("");
    double reportPressure = 1e-4;
    bool twoStep = false, noPlots = false, fixSoftness = false, fixHardShape = false;
    std::vector<std::string> validateTables;
    std::string coeffsPath;
    bool averagePackings = false;
    int crossFolds = 0;
    unsigned crossSeed = 1;
    RheologyFitSettings settings;
    std::string pressureLaw = "paper";

    CLI::App app{"granularFit: fits phiC(mu), the pressure law and the stress-ratio law of Chialvo, Sun & Sundaresan\n"
                 "(2012) to steady simple-shear results (CSV from granularSweep) by Levenberg-Marquardt, and writes\n"
                 "  granularRheologyCoeffs  OpenFOAM dictionary fragment for ChialvoSunSundaresanCoeffs { #include ... }\n"
                 "  report.md, *.png        tables vs the paper, well-posedness, plots (python3 + matplotlib)\n"
                 "  fit.json                the fit, states with residuals and the model curves"};
    app.add_option("results", inputs, "results table(s), CSV (not needed with --validate and --coeffs)")
        ->check(CLI::ExistingFile);
    app.add_option("--output-dir,-o", outputDir, "directory for the outputs (created)")->capture_default_str();
    app.add_option("--mu", reportMu, "friction coefficient the dictionary and the well-posedness are for "
                                     "(default: the only one in the table)");
    app.add_option("--low-rate-max", settings.lowRateMax, "only states with gammaHat <= this enter the phiC separatrix "
                                                          "(default: all)");
    app.add_option("--hard-rate-max", settings.stressRatio.hardRateMax,
                   "states with gammaHat <= this fix the hard-particle law etaHard(I)")->capture_default_str();
    app.add_flag("--free-exponents", settings.pressure.freeExponents, "also fit the exponents 2/3, 1/2, 2 of the pressure law");
    app.add_flag("--per-mu-exponents", settings.pressure.exponentsPerFriction,
                 "with --free-exponents: one set of exponents per friction coefficient (default: shared)");
    app.add_flag("--free-phic", settings.pressure.freePhiC, "refit phiC with the pressure law (default: the separatrix value)");
    app.add_flag("--weight-by-errors", settings.pressure.weightByErrors,
                 "weight the pressure fit by the states' own errors: ln pHat residuals divided by pHatErr/pHat "
                 "(in quadrature with --error-floor)");
    app.add_flag("--per-mu-rate-coefficients", settings.pressure.rateCoefficientsPerFriction,
                 "fit alphaInt and alphaInert per friction coefficient (default: one value shared by all, the paper's form)");
    app.add_option("--pressure-law", pressureLaw,
                   "form of the pressure law above phiC: 'paper' (pQS + pInt, the default), 'power-blend' "
                   "((pQS^n + pInt^n)^(1/n), blendExponent n fitted, shared by all mu) or 'dense-inertial' "
                   "(pQS + (pInt^2 + pQS alphaDense gammaHat^2)/(pInt + pQS), denseBlend 1, alphaDense fitted, "
                   "shared by all mu); both extensions, not the paper's")
        ->check(CLI::IsMember({"paper", "power-blend", "dense-inertial"}))
        ->capture_default_str();
    app.add_flag("--per-mu-blend-exponent", settings.pressure.blendExponentPerFriction,
                 "with --pressure-law power-blend: one blendExponent per friction coefficient (default: shared)");
    app.add_option("--error-floor", settings.pressure.errorFloor,
                   "with --weight-by-errors: relative error added in quadrature to every state's, >= 0")
        ->capture_default_str();
    app.add_option("--max-overlap", settings.maxOverlap,
                   "leave out states whose mean overlap delta/d exceeds this (the paper keeps <= 0.07), > 0")
        ->capture_default_str();
    app.add_flag("--phic-from-blend-fit", settings.phiCFromBlendFit,
                 "take phiC from the blended law fitted to the low-rate isochores instead of their slope crossing");
    app.add_flag("--two-step", twoStep, "stress ratio as the paper's two steps only, without the joint refinement "
                                        "(its softness errors are conditional on the hard law)");
    app.add_flag("--fix-hard-shape", fixHardShape, "fit only etaS of the hard-particle law; keep I0, alpha1, beta1 at the "
                                                   "paper's values (few low-rate states)");
    app.add_flag("--fix-softness", fixSoftness, "keep gammaHat0, alpha2, beta2 at the paper's values (data that do not "
                                                "reach gammaHat ~ 0.1); the hard law is then fitted with that softness");
    app.add_option("--report-pressure", reportPressure, "pHat at which the rate-weakening range is reported, > 0")
        ->capture_default_str();
    app.add_flag("--no-plots", noPlots, "do not run the plotting script");
    app.add_option("--python", python, "python3 with matplotlib for the plots")->capture_default_str();
    app.add_option("--validate", validateTables,
                   "predict the states of this results table (not fitted to) with the fitted constants, or with --coeffs; "
                   "writes validation.md and validation.json, the paper's constants side by side; repeat for more tables")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    app.add_flag("--average-packings", averagePackings,
                 "states that differ only in their seed (initial packings of one state) count as one: their mean, with "
                 "the standard error across packings; in the fitted tables and the --validate tables alike");
    app.add_option("--coeffs", coeffsPath, "with --validate: a granularRheologyCoeffs dictionary to validate instead of fitting "
                                           "(its friction coefficient: --mu, or the only one of the table)");
    app.add_option("--cross-validate", crossFolds, "K-fold cross-validation of the fit on the results table(s): fit on K-1 "
                                                   "folds, predict the held-out one; writes crossValidation.md and .json");
    app.add_option("--cross-validate-seed", crossSeed, "seed of the shuffle that deals the states into folds")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    settings.stressRatio.joint = !twoStep;
    settings.pressure.freeBlendExponent = pressureLaw == "power-blend";
    settings.pressure.denseInertial = pressureLaw == "dense-inertial";
    settings.stressRatio.fitSoftness = !fixSoftness;
    settings.stressRatio.fitHardShape = !fixHardShape;

    try
    {
        requirePositive("--report-pressure", reportPressure);
        requirePositive("--max-overlap", settings.maxOverlap);
        if (!(settings.pressure.errorFloor >= 0.0)) throw FitDataError("--error-floor must be >= 0");
        if (app.count("--error-floor") && !settings.pressure.weightByErrors)
            throw FitDataError("--error-floor is only used with --weight-by-errors");
        if (settings.pressure.exponentsPerFriction && !settings.pressure.freeExponents)
            throw FitDataError("--per-mu-exponents is only used with --free-exponents");
        if (settings.pressure.blendExponentPerFriction && !settings.pressure.freeBlendExponent)
            throw FitDataError("--per-mu-blend-exponent is only used with --pressure-law power-blend");
        if (!coeffsPath.empty() && app.count("--pressure-law"))
            throw FitDataError("--pressure-law selects a fit; with --coeffs the dictionary's blendExponent and denseBlend "
                               "give the form");
        if (!coeffsPath.empty() && validateTables.empty()) throw FitDataError("--coeffs is only used with --validate");
        if (!coeffsPath.empty() && !inputs.empty())
            throw FitDataError("--coeffs: give either a dictionary to validate or results tables to fit, not both");
        if (app.count("--cross-validate") && crossFolds < 2) throw FitDataError("--cross-validate: K must be 2 or more");
        if (inputs.empty() && coeffsPath.empty())
            throw FitDataError("no results table to fit (a positional argument), and no --validate with --coeffs");
        const std::filesystem::path dir(outputDir);
        // Read before the fit: a bad table stops at once.
        DataSet heldOut = readTables(validateTables, [](const std::string& path) { return readForOption("--validate", path); });
        if (averagePackings) heldOut = averagedOverPackings(heldOut);
        if (!coeffsPath.empty())
        {
            const ModelConstants constants = readCoeffs(coeffsPath);
            const double mu = chooseFriction(heldOut, reportMu);
            const Validation v = validateConstants(heldOut, constants, mu, displayPath(coeffsPath), {settings.maxOverlap});
            std::filesystem::create_directories(dir);
            std::ostringstream md;
            writeValidationMarkdown(md, v);
            writeText(dir / "validation.md", md.str());
            writeText(dir / "validation.json", validationToJson(v).dump(1) + "\n");
            std::cerr << "granularFit: wrote validation.md and validation.json in " << dir.string() << "\n";
            return 0;
        }
        const DataSet data = averagePackings ? averagedOverPackings(readAll(inputs)) : readAll(inputs);
        const double mu = chooseFriction(data, reportMu);
        std::cerr << "granularFit: " << data.rows.size() << " states from " << data.source << "\n";
        const RheologyFit fit = fitRheology(data, settings);
        if (fit.leftOutByOverlap > 0)
            std::cerr << "granularFit: " << fit.leftOutByOverlap << " states with a mean overlap above " << settings.maxOverlap
                      << " left out (--max-overlap)\n";
        const FrictionFit& reported = fit.friction(mu);
        const WellPosedness w = assessWellPosedness(reported.constants, reportPressure);

        std::filesystem::create_directories(dir);
        std::ostringstream dictionary;
        writeCoeffsDictionary(dictionary, reported.constants, reported.errors,
                              {"granularRheologyCoeffs: constants of the Chialvo, Sun & Sundaresan (2012) rheology",
                               "fitted by granularFit " GRANULAR_FIT_VERSION " on " + utcNow(),
                               "from " + data.source + " (" + std::to_string(data.rows.size()) + " states)",
                               "for friction coefficient mu = " + formatMu(mu) + "; phiC from "
                                   + (settings.pressure.freePhiC ? "the pressure-law fit (--free-phic)" : "the isochore separatrix (" + reported.phiCMethod + ")"),
                               "use: ChialvoSunSundaresanCoeffs { d 1e-3; rhoS 2500; k 7e7; #include \"granularRheologyCoeffs\" }"});
        writeText(dir / "granularRheologyCoeffs", dictionary.str());
        writeText(dir / "fit.json", fitToJson(fit, mu, w).dump(1) + "\n");

        std::vector<std::string> plots;
        if (!noPlots)
        {
            const std::string command = python + " " GRANULAR_FIT_PLOT_SCRIPT " '" + (dir / "fit.json").string() + "' '" + dir.string() + "'";
            if (std::system(command.c_str()) != 0) std::cerr << "granularFit: warning: the plotting script failed: " << command << "\n";
            for (const char* p : plotNames)
            {
                if (std::filesystem::exists(dir / p)) plots.emplace_back(p);
            }
        }
        std::ostringstream report;
        writeMarkdownReport(report, fit, mu, w, plots);
        writeText(dir / "report.md", report.str());
        std::cerr << "granularFit: wrote " << (dir / "granularRheologyCoeffs").string() << ", report.md, fit.json and "
                  << plots.size() << " plots in " << dir.string() << "\n";
        if (!validateTables.empty())
        {
            const Validation v = validateConstants(heldOut, reported.constants, mu, "the fit of " + data.source, {settings.maxOverlap});
            std::ostringstream md;
            writeValidationMarkdown(md, v);
            writeText(dir / "validation.md", md.str());
            writeText(dir / "validation.json", validationToJson(v).dump(1) + "\n");
            std::cerr << "granularFit: wrote validation.md and validation.json in " << dir.string() << "\n";
        }
        if (crossFolds >= 2)
        {
            const Validation v = crossValidate(data, settings, crossFolds, crossSeed);
            std::ostringstream md;
            writeValidationMarkdown(md, v);
            writeText(dir / "crossValidation.md", md.str());
            writeText(dir / "crossValidation.json", validationToJson(v).dump(1) + "\n");
            std::cerr << "granularFit: wrote crossValidation.md and crossValidation.json in " << dir.string() << "\n";
        }
    }
    catch (const std::exception& e)
    {
        std::cerr << "granularFit: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
