// The granularFit command end to end on a synthetic table: CSV in, dictionary,
// report and JSON out.
#include "coeffsDictionary.hpp"
#include "resultsCsv.hpp"
#include "syntheticData.hpp"
#include "testFiles.hpp"

#include "modelConstants.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace granular;
using namespace granular::fit;
namespace fs = std::filesystem;
using test::freshDirectory;
using test::readText;

namespace
{
// Synthetic states for mu = 0.1 and 0.5 as a results table.
void writeSyntheticTable(const fs::path& path)
{
    std::ofstream csv(path);
    csv << resultsHeader();
    for (double mu : {0.1, 0.5})
    {
        for (const StateRow& row : test::syntheticStates(mu, tableII(mu)).rows) csv << formatResultsRow(row);
    }
}

int run(const std::string& command)
{
    return std::system((command + " 2>/dev/null").c_str());
}
}  // namespace

TEST(GranularFitCli, WritesADictionaryTheParserAcceptsAndAReport)
{
    const fs::path dir = freshDirectory("granularFitCli");
    writeSyntheticTable(dir / "results.csv");
    ASSERT_EQ(run(std::string(GRANULAR_FIT_EXE) + " " + (dir / "results.csv").string() + " --no-plots --mu 0.5 -o "
                  + (dir / "out").string()),
              0);

    std::ifstream dictionary(dir / "out" / "granularRheologyCoeffs");
    const ModelConstants fitted = constantsFromDictionary(parseCoeffsDictionary(dictionary, "granularRheologyCoeffs"), "d");
    EXPECT_NEAR(fitted.phiC, 0.587, 0.002);
    EXPECT_NEAR(fitted.alphaQS, 0.20, 0.03);

    const std::string report = readText(dir / "out" / "report.md");
    EXPECT_NE(report.find("| 0.5 | 0.58"), std::string::npos) << report;
    EXPECT_NE(report.find("Well-posedness of the fitted law (mu = 0.5)"), std::string::npos);
    EXPECT_NE(report.find("well posed for"), std::string::npos);

    const auto json = nlohmann::json::parse(readText(dir / "out" / "fit.json"));
    EXPECT_EQ(json["states"], 240);
    EXPECT_EQ(json["frictions"].size(), 2u);
    EXPECT_EQ(json["points"].size(), 240u);
    EXPECT_FALSE(json["curves"]["isochores"][1]["lines"].empty());
    fs::remove_all(dir);
}

TEST(GranularFitCli, SeveralFrictionsWithoutMuIsAnErrorThatSaysSo)
{
    const fs::path dir = freshDirectory("granularFitCliMu");
    writeSyntheticTable(dir / "results.csv");
    const std::string command = std::string(GRANULAR_FIT_EXE) + " " + (dir / "results.csv").string() + " --no-plots -o "
                                + (dir / "out").string() + " 2>" + (dir / "err").string();
    EXPECT_NE(std::system(command.c_str()), 0);
    EXPECT_NE(readText(dir / "err").find("say with --mu"), std::string::npos);
    fs::remove_all(dir);
}

TEST(GranularFitCli, TheDictionaryNamesItsSourceRelativeToTheCurrentDirectory)
{
    // Issue 12: a committed dictionary must not carry the absolute path of the machine.
    const fs::path dir = freshDirectory("granularFitCliRelative");
    fs::create_directories(dir / "sweep");
    writeSyntheticTable(dir / "sweep" / "results.csv");
    ASSERT_EQ(run("cd " + dir.string() + " && " + GRANULAR_FIT_EXE + " " + (dir / "sweep" / "results.csv").string()
                  + " --no-plots --mu 0.5 -o out"),
              0);
    const std::string dictionary = readText(dir / "out" / "granularRheologyCoeffs");
    EXPECT_NE(dictionary.find("// from sweep/results.csv (240 states)"), std::string::npos) << dictionary;
    EXPECT_EQ(dictionary.find(dir.string()), std::string::npos) << dictionary;
    fs::remove_all(dir);
}

TEST(GranularFitCli, PressureLawPowerBlendFitsAndWritesTheBlendExponent)
{
    const fs::path dir = freshDirectory("granularFitCliBlend");
    {
        std::ofstream csv(dir / "results.csv");
        csv << resultsHeader();
        ModelConstants truth = tableII(0.5);
        truth.blendExponent = 2.0;
        for (const StateRow& row : test::syntheticStates(0.5, truth).rows) csv << formatResultsRow(row);
    }
    const std::string base = std::string(GRANULAR_FIT_EXE) + " " + (dir / "results.csv").string() + " --no-plots -o ";
    ASSERT_EQ(run(base + (dir / "paper").string()), 0);
    ASSERT_EQ(run(base + (dir / "blend").string() + " --pressure-law power-blend"), 0);
    EXPECT_NE(run(base + (dir / "bad").string() + " --pressure-law nonsense"), 0);
    auto read = [&](const char* sub) {
        std::ifstream in(dir / sub / "granularRheologyCoeffs");
        return constantsFromDictionary(parseCoeffsDictionary(in, "granularRheologyCoeffs"), sub);
    };
    EXPECT_EQ(read("paper").blendExponent, 1.0);
    EXPECT_NEAR(read("blend").blendExponent, 2.0, 0.15);  // 2 % noise
    EXPECT_NE(readText(dir / "paper" / "granularRheologyCoeffs").find("blendExponent  1; // fixed"), std::string::npos);
    fs::remove_all(dir);
}

TEST(GranularFitCli, PressureLawDenseInertialFitsAndWritesTheDenseEntries)
{
    const fs::path dir = freshDirectory("granularFitCliDense");
    {
        std::ofstream csv(dir / "results.csv");
        csv << resultsHeader();
        ModelConstants truth = tableII(0.5);
        truth.denseBlend = 1.0;
        truth.alphaDense = 3.0;
        for (const StateRow& row : test::syntheticStates(0.5, truth).rows) csv << formatResultsRow(row);
    }
    const std::string base = std::string(GRANULAR_FIT_EXE) + " " + (dir / "results.csv").string() + " --no-plots -o ";
    ASSERT_EQ(run(base + (dir / "dense").string() + " --pressure-law dense-inertial"), 0);
    // Only with the power blend; the two dense forms do not combine.
    EXPECT_NE(run(base + (dir / "bad").string() + " --pressure-law dense-inertial --per-mu-blend-exponent"), 0);
    // Exponents per friction only with free exponents; reported per mu.
    EXPECT_NE(run(base + (dir / "bad").string() + " --per-mu-exponents"), 0);
    ASSERT_EQ(run(base + (dir / "exponents").string() + " --pressure-law dense-inertial --free-exponents --per-mu-exponents"), 0);
    EXPECT_NE(readText(dir / "exponents" / "report.md").find("Exponents per friction (--per-mu-exponents)"), std::string::npos);
    std::ifstream in(dir / "dense" / "granularRheologyCoeffs");
    const ModelConstants fitted = constantsFromDictionary(parseCoeffsDictionary(in, "granularRheologyCoeffs"), "dense");
    EXPECT_EQ(fitted.denseBlend, 1.0);
    EXPECT_NEAR(fitted.alphaDense, 3.0, 0.3);  // 2 % noise on pHat (3.03 here)
    fs::remove_all(dir);
}
