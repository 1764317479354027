// granularFit's prediction measure (issue 13): constants evaluated on states
// they did not see. Expected numbers come from the data's construction: data
// drawn without noise from known constants, and perturbations whose effect
// on the law is known by hand (the blend is homogeneous of degree 1 in its
// three contributions; eta depends on etaS additively).
#include "coeffsDictionary.hpp"
#include "fitDataError.hpp"
#include "resultsCsv.hpp"
#include "syntheticData.hpp"
#include "testFiles.hpp"
#include "validation.hpp"

#include "modelConstants.hpp"
#include "pressureLaw.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace granular;
using namespace granular::fit;
namespace fs = std::filesystem;
using test::freshDirectory;
using test::readText;

namespace
{
DataSet noiseless(double mu)
{
    test::SyntheticDesign design;
    design.noise = 0.0;
    return test::syntheticStates(mu, tableII(mu), design);
}

const GroupSummary& group(const PredictionTable& t, const std::string& name)
{
    for (const GroupSummary& g : t.groups)
    {
        if (g.group == name) return g;
    }
    throw std::runtime_error("no group " + name);
}

}  // namespace

TEST(Validation, ErrorSummaryByHand)
{
    const ErrorSummary s = summariseErrors({0.1, -0.3, 0.2, std::nan("")}, 0.15);
    EXPECT_EQ(s.count, 3u);
    EXPECT_DOUBLE_EQ(s.median, 0.1);
    EXPECT_DOUBLE_EQ(s.medianAbs, 0.2);
    EXPECT_DOUBLE_EQ(s.maxAbs, 0.3);
    EXPECT_EQ(s.withinTolerance, 1u);
    const ErrorSummary even = summariseErrors({0.1, -0.3, 0.2, 0.4}, 0.15);
    EXPECT_DOUBLE_EQ(even.median, 0.15);
}

TEST(Validation, TheTrueConstantsPredictTheirOwnStatesExactly)
{
    const Validation v = validateConstants(noiseless(0.5), tableII(0.5), 0.5, "truth", {});
    ASSERT_EQ(v.tested.states.size(), 120u);
    for (const GroupSummary& g : v.tested.groups)
    {
        EXPECT_GT(g.p.count, 0u) << g.group << ": the design covers every regime";
        EXPECT_LT(g.p.maxAbs, 1e-12) << g.group;
        EXPECT_LT(g.eta.maxAbs, 1e-12) << g.group;
        EXPECT_EQ(g.p.withinTolerance, g.p.count);
    }
    // The paper's constants are the truth here, so its column is exact too.
    EXPECT_LT(group(v.paper, "all").p.maxAbs, 1e-12);
}

TEST(Validation, SolidFractionErrorIsTheShiftOfTheStatesPhi)
{
    // Each state's pHat is the law's at phi + 0.002 (forward law only) but
    // labelled phi: the inferred solid fraction is 0.002 above, at every state.
    DataSet data = noiseless(0.5);
    for (StateRow& row : data.rows) row.pHat = blendedPressure(row.phi + 0.002, row.gammaHat, tableII(0.5));
    const Validation v = validateConstants(data, tableII(0.5), 0.5, "truth", {});
    for (const StatePrediction& s : v.tested.states) EXPECT_NEAR(s.phiError, 0.002, 1e-9) << s.state.source;
    const GroupSummary& all = group(v.tested, "all");
    EXPECT_NEAR(all.phi.median, 0.002, 1e-9);
    EXPECT_EQ(all.phi.withinTolerance, all.phi.count) << "0.002 is within the 0.003 tolerance";
    EXPECT_GT(all.p.maxAbs, 0.15) << "while p is off by more than 15 % somewhere (next to phiC)";
    std::ostringstream md;
    writeValidationMarkdown(md, v);
    EXPECT_NE(md.str().find("## Inferred solid fraction"), std::string::npos);
    EXPECT_NE(md.str().find("+0.0020"), std::string::npos);
    EXPECT_EQ(validationToJson(v)["tested"]["summary"]["all"]["phi"]["withinTolerance"], all.phi.count);
}

TEST(Validation, ScaledPressureCoefficientsGiveTheScaleAsTheError)
{
    // Both blends (additive above phiC, harmonic below) are homogeneous of
    // degree 1 in (pQS, pInt, pInert): scaling all three coefficients by 1.2
    // scales p by 1.2, an error of +20 % at every state.
    ModelConstants scaled = tableII(0.5);
    scaled.alphaQS *= 1.2;
    scaled.alphaInt *= 1.2;
    scaled.alphaInert *= 1.2;
    const Validation v = validateConstants(noiseless(0.5), scaled, 0.5, "scaled", {});
    for (const StatePrediction& s : v.tested.states) EXPECT_NEAR(s.pError, 0.2, 1e-12) << s.state.source;
    const GroupSummary& all = group(v.tested, "all");
    EXPECT_NEAR(all.p.median, 0.2, 1e-12);
    EXPECT_NEAR(all.p.maxAbs, 0.2, 1e-12);
    EXPECT_EQ(all.p.withinTolerance, 0u) << "20 % is outside the 15 % tolerance";
    EXPECT_LT(all.eta.maxAbs, 1e-12) << "eta at the measured I does not depend on the pressure law";
}

TEST(Validation, ShiftedYieldStressRatioGivesItsShareOfEta)
{
    // eta = etaS + alpha1 f(I) - etaSoft: etaS + 0.01 adds 0.01 to every eta.
    ModelConstants shifted = tableII(0.5);
    shifted.etaS += 0.01;
    const DataSet data = noiseless(0.5);
    const Validation v = validateConstants(data, shifted, 0.5, "shifted", {});
    for (std::size_t i = 0; i < v.tested.states.size(); ++i)
    {
        const StatePrediction& s = v.tested.states[i];
        EXPECT_NEAR(s.etaError, 0.01 / s.state.eta, 1e-12) << s.state.source;
        EXPECT_LT(std::fabs(s.pError), 1e-12);
    }
}

TEST(Validation, StatesDeepInEachRegimeAreClassifiedSo)
{
    const ModelConstants c = tableII(0.5);
    auto state = [&](double phi, double rate) {
        StateRow r;
        r.mu = 0.5;
        r.phi = phi;
        r.gammaHat = rate;
        r.pHat = 1.0;  // any positive value: the class depends on phi and rate only
        return r;
    };
    // By hand: at phiC + 0.05, 1e-6: pQS = 0.20 * 0.05^(2/3) = 0.027 >> pInt = 0.099e-3.
    EXPECT_EQ(classifyState(state(c.phiC + 0.05, 1e-6), c), Regime::quasiStatic);
    // At phiC + 0.001, 1e-1: pQS = 0.002 < pInt = 0.031.
    EXPECT_EQ(classifyState(state(c.phiC + 0.001, 1e-1), c), Regime::intermediate);
    // At phiC - 0.06, 1e-6: pInert = 0.021e-12/0.0036 = 5.8e-12 << pInt = 9.9e-5, so the
    // harmonic blend is pInert's, the inertial weight p/pInert is close to 1.
    EXPECT_EQ(classifyState(state(c.phiC - 0.06, 1e-6), c), Regime::inertial);
}

TEST(Validation, OtherFrictionsAndLargeOverlapsAreLeftOutAndCounted)
{
    DataSet data = noiseless(0.5);
    const DataSet other = noiseless(0.1);
    data.rows.insert(data.rows.end(), other.rows.begin(), other.rows.end());
    data.rows[0].overlap = 0.2;
    const Validation v = validateConstants(data, tableII(0.5), 0.5, "truth", {0.07});
    EXPECT_EQ(v.leftOutByFriction, 120u);
    EXPECT_EQ(v.leftOutByOverlap, 1u);
    EXPECT_EQ(v.tested.states.size(), 119u);
}

TEST(Validation, NoStateOfThatFrictionIsAnErrorNamingTheOption)
{
    try
    {
        validateConstants(noiseless(0.1), tableII(0.5), 0.5, "truth", {});
        FAIL() << "no state with mu = 0.5";
    }
    catch (const FitDataError& e)
    {
        EXPECT_NE(std::string(e.what()).find("--validate"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("mu = 0.5"), std::string::npos) << e.what();
    }
}

TEST(Validation, CrossValidationPredictsEveryStateOnceAndRecoversNoiselessData)
{
    DataSet data = noiseless(0.5);
    RheologyFitSettings settings;
    const Validation v = crossValidate(data, settings, 4, 3);
    ASSERT_EQ(v.tested.states.size(), data.rows.size());
    EXPECT_EQ(v.notes.size(), 4u);
    std::multiset<std::string> sources;
    for (const StatePrediction& s : v.tested.states) sources.insert(s.state.source);
    for (const StateRow& r : data.rows) EXPECT_EQ(sources.count(r.source), 1u) << r.source;
    // Noiseless data of the paper's law: each fold's fit is close to the
    // truth, so the held-out errors are small (phiC is located within ~1e-4,
    // which moves p by up to ~2 % at 0.003 from phiC).
    EXPECT_LT(group(v.tested, "all").p.medianAbs, 0.01);
    EXPECT_LT(group(v.tested, "all").p.maxAbs, 0.05);
    EXPECT_LT(group(v.tested, "all").eta.maxAbs, 0.01);
}

TEST(Validation, CrossValidationSeesAPerturbedTable)
{
    // A table whose p is the law's times 1.3 below phiC - 0.01 only: no single
    // set of the paper's fixed-exponent constants passes through it, so the
    // held-out errors cannot all vanish.
    DataSet data = noiseless(0.5);
    for (StateRow& r : data.rows)
    {
        if (r.phi < tableII(0.5).phiC - 0.01) r.pHat *= 1.3;
    }
    const Validation v = crossValidate(data, RheologyFitSettings{}, 4, 3);
    EXPECT_GT(group(v.tested, "all").p.maxAbs, 0.05);
}

TEST(Validation, CrossValidationNeedsTwoFoldsAtLeast)
{
    try
    {
        crossValidate(noiseless(0.5), RheologyFitSettings{}, 1, 1);
        FAIL();
    }
    catch (const FitDataError& e)
    {
        EXPECT_NE(std::string(e.what()).find("--cross-validate"), std::string::npos) << e.what();
    }
}

TEST(Validation, CommandLineValidatesADictionaryAndRejectsBadInputByOption)
{
    const fs::path dir = freshDirectory("granularFitValidate");
    {
        std::ofstream csv(dir / "heldOut.csv");
        csv << resultsHeader();
        for (const StateRow& row : noiseless(0.5).rows) csv << formatResultsRow(row);
        ModelConstants scaled = tableII(0.5);
        scaled.alphaQS *= 1.2;
        scaled.alphaInt *= 1.2;
        scaled.alphaInert *= 1.2;
        std::ofstream dictionary(dir / "granularRheologyCoeffs");
        ModelConstants noErrors;
        for (const char* name : modelConstantNames) *constantByName(noErrors, name) = std::nan("");
        writeCoeffsDictionary(dictionary, scaled, noErrors, {"test"});
    }
    const std::string exe = GRANULAR_FIT_EXE;
    const std::string held = (dir / "heldOut.csv").string(), coeffs = (dir / "granularRheologyCoeffs").string();
    ASSERT_EQ(std::system((exe + " --validate " + held + " --coeffs " + coeffs + " -o " + (dir / "out").string()
                           + " 2>/dev/null").c_str()),
              0);
    const auto json = nlohmann::json::parse(readText(dir / "out" / "validation.json"));
    // Written with 8 significant digits: the scale 1.2 within 1e-7.
    EXPECT_NEAR(json["tested"]["summary"]["all"]["p"]["medianError"].get<double>(), 0.2, 1e-6);
    // The CSV carries 10 significant digits: the paper's constants (the truth) within 1e-8.
    EXPECT_NEAR(json["paper"]["summary"]["all"]["p"]["maxAbsError"].get<double>(), 0.0, 1e-8);
    EXPECT_NE(readText(dir / "out" / "validation.md").find("| quasi-static |"), std::string::npos);
    EXPECT_NEAR(json["tested"]["constants"]["alphaInt"].get<double>(), 1.2 * tableII(0.5).alphaInt, 1e-8);
    EXPECT_DOUBLE_EQ(json["paper"]["constants"]["phiC"].get<double>(), tableII(0.5).phiC);

    auto fails = [&](const std::string& arguments, const std::string& expected) {
        const std::string command = exe + " " + arguments + " -o " + (dir / "bad").string() + " 2>" + (dir / "err").string();
        EXPECT_NE(std::system(command.c_str()), 0) << arguments;
        EXPECT_NE(readText(dir / "err").find(expected), std::string::npos) << arguments << ": " << readText(dir / "err");
    };
    fails("--coeffs " + coeffs, "--coeffs is only used with --validate");
    fails("--validate " + held + " --coeffs " + (dir / "missing").string(), "--coeffs: ");
    fails("--validate " + coeffs + " --coeffs " + coeffs, "--validate: ");
    fails("--validate " + held + " --coeffs " + held, "--coeffs: ");
    fails(held + " --cross-validate 1", "--cross-validate");
    fails("--validate " + held + " --coeffs " + coeffs + " --mu 0.3", "--validate: ");
    fs::remove_all(dir);
}
