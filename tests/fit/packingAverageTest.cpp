// --average-packings (issue 13): runs of one state from several initial
// packings become one state, their mean with the standard error across
// packings. Expected numbers are worked by hand from the rows below.
#include "coeffsDictionary.hpp"
#include "dataSet.hpp"
#include "fitDataError.hpp"
#include "resultsCsv.hpp"
#include "syntheticData.hpp"
#include "testFiles.hpp"

#include "modelConstants.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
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
StateRow packing(double seed, double pHat, double pHatErr, const std::string& source)
{
    StateRow row;
    row.mu = 0.5;
    row.phi = 0.59;
    row.gammaHat = 1e-3;
    row.contact = "hooke";
    row.restitution = 0.7;
    row.particles = 2000;
    row.strain = 10;
    row.seed = seed;
    row.steps = 100;
    row.wallTime = 2;
    row.pHat = pHat;
    row.pHatErr = pHatErr;
    row.tauHat = 0.4 * pHat;
    row.tauHatErr = 0.4 * pHatErr;
    row.eta = 0.4;
    row.etaErr = 0.01;
    row.overlap = 0.001 * seed;
    row.source = source;
    return row;
}

}  // namespace

TEST(PackingAverage, SeedsOfOneStateBecomeTheirMeanWithTheErrorAcrossPackings)
{
    DataSet data;
    data.source = "a.csv, b.csv";
    data.rows = {packing(1, 1.0, 0.1, "a.csv:2"), packing(2, 3.0, 0.1, "a.csv:3"), packing(7, 2.0, 0.4, "b.csv:5")};
    StateRow otherStrain = packing(1, 5.0, 0.1, "a.csv:4");
    otherStrain.strain = 20;
    data.rows.push_back(otherStrain);

    const DataSet merged = averagedOverPackings(data);
    ASSERT_EQ(merged.rows.size(), 2u);
    const StateRow& m = merged.rows[0];
    EXPECT_DOUBLE_EQ(m.pHat, 2.0);
    // s^2 = ((1-2)^2 + (3-2)^2 + 0) / 2 = 1, s^2/n = 1/3; block errors (0.01 + 0.01 + 0.16) / 3 / 3 = 0.02.
    EXPECT_NEAR(m.pHatErr, std::sqrt(1.0 / 3.0 + 0.02), 1e-12);
    EXPECT_NEAR(m.tauHat, 0.8, 1e-12);
    EXPECT_NEAR(m.eta, 0.4, 1e-12);
    // All three etas are equal: only the block errors remain, 0.01 / sqrt(3).
    EXPECT_NEAR(m.etaErr, 0.01 / std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(m.overlap, 0.01 / 3.0, 1e-12);
    EXPECT_TRUE(std::isnan(m.seed));
    EXPECT_DOUBLE_EQ(m.steps, 300.0);
    EXPECT_DOUBLE_EQ(m.wallTime, 6.0);
    EXPECT_EQ(m.source, "a.csv:2+3+b.csv:5");
    // Another strain is another state: unchanged.
    EXPECT_DOUBLE_EQ(merged.rows[1].pHat, 5.0);
    EXPECT_DOUBLE_EQ(merged.rows[1].pHatErr, 0.1);
    EXPECT_EQ(merged.rows[1].seed, 1.0);
    EXPECT_EQ(merged.source, "a.csv, b.csv (4 runs, packings averaged: 2 states)");
}

TEST(PackingAverage, ATableWithOnePackingPerStateIsUnchanged)
{
    DataSet data;
    data.source = "a.csv";
    data.rows = {packing(1, 1.0, 0.1, "a.csv:2")};
    data.rows.push_back(packing(1, 2.0, 0.1, "a.csv:3"));
    data.rows[1].phi = 0.6;
    const DataSet merged = averagedOverPackings(data);
    ASSERT_EQ(merged.rows.size(), 2u);
    EXPECT_EQ(merged.source, "a.csv");
    EXPECT_DOUBLE_EQ(merged.rows[0].pHatErr, 0.1);
    EXPECT_EQ(merged.rows[1].source, "a.csv:3");
}

TEST(PackingAverage, TheSamePackingTwiceIsAnErrorNamingBothRows)
{
    DataSet data;
    data.rows = {packing(1, 1.0, 0.1, "a.csv:2"), packing(2, 3.0, 0.1, "a.csv:3"), packing(1, 1.0, 0.1, "b.csv:7")};
    try
    {
        averagedOverPackings(data);
        FAIL() << "no error";
    }
    catch (const FitDataError& e)
    {
        EXPECT_NE(std::string(e.what()).find("a.csv:2 and b.csv:7 are the same state with the same seed"), std::string::npos)
            << e.what();
    }
}

// Two held-out tables of the same noiseless states, the second's pressures
// 1.4 times the truth: averaged, every state is 1.2 times the truth, and the
// true constants under-predict each by 1/1.2 - 1; not averaged, each table's
// states count on their own.
TEST(PackingAverage, CommandLineAveragesRepeatedValidateTables)
{
    const fs::path dir = freshDirectory("granularFitPackings");
    test::SyntheticDesign design;
    design.noise = 0.0;
    const DataSet truth = test::syntheticStates(0.5, tableII(0.5), design);
    {
        std::ofstream first(dir / "seed1.csv"), second(dir / "seed2.csv");
        first << resultsHeader();
        second << resultsHeader();
        for (StateRow row : truth.rows)
        {
            row.seed = 1;
            first << formatResultsRow(row);
            row.seed = 2;
            row.pHat *= 1.4;
            row.tauHat *= 1.4;
            second << formatResultsRow(row);
        }
        std::ofstream dictionary(dir / "granularRheologyCoeffs");
        ModelConstants noErrors;
        for (const char* name : modelConstantNames) *constantByName(noErrors, name) = std::nan("");
        writeCoeffsDictionary(dictionary, tableII(0.5), noErrors, {"test"});
    }
    const std::string common = std::string(GRANULAR_FIT_EXE) + " --validate " + (dir / "seed1.csv").string()
                               + " --validate " + (dir / "seed2.csv").string() + " --coeffs "
                               + (dir / "granularRheologyCoeffs").string();
    ASSERT_EQ(std::system((common + " --average-packings -o " + (dir / "averaged").string() + " 2>/dev/null").c_str()), 0);
    ASSERT_EQ(std::system((common + " -o " + (dir / "each").string() + " 2>/dev/null").c_str()), 0);
    const auto averaged = nlohmann::json::parse(readText(dir / "averaged" / "validation.json"));
    const auto each = nlohmann::json::parse(readText(dir / "each" / "validation.json"));
    EXPECT_EQ(averaged["tested"]["states"].size(), truth.rows.size());
    EXPECT_EQ(each["tested"]["states"].size(), 2 * truth.rows.size());
    EXPECT_NEAR(averaged["tested"]["summary"]["all"]["p"]["medianError"].get<double>(), 1.0 / 1.2 - 1.0, 1e-6);
    EXPECT_NEAR(averaged["tested"]["summary"]["all"]["p"]["maxAbsError"].get<double>(), 1.0 - 1.0 / 1.2, 1e-6);
    EXPECT_NEAR(each["tested"]["summary"]["all"]["p"]["maxAbsError"].get<double>(), 1.0 - 1.0 / 1.4, 1e-6);
    fs::remove_all(dir);
}

// The fitted tables too: two packings of every state, one at the synthetic
// pressures, one at 1.4 times them, fit as one table at 1.2 times them.
TEST(PackingAverage, TheFitOfAveragedPackingsIsTheFitOfTheirMean)
{
    const fs::path dir = freshDirectory("granularFitPackingsFit");
    const DataSet states = test::syntheticStates(0.5, tableII(0.5));
    {
        std::ofstream first(dir / "seed1.csv"), second(dir / "seed2.csv"), mean(dir / "mean.csv");
        for (std::ofstream* out : {&first, &second, &mean}) *out << resultsHeader();
        for (StateRow row : states.rows)
        {
            const auto scaled = [&row](double factor, double seed) {
                StateRow r = row;
                r.seed = seed;
                r.pHat *= factor;
                r.tauHat *= factor;
                return r;
            };
            first << formatResultsRow(scaled(1.0, 1));
            second << formatResultsRow(scaled(1.4, 2));
            mean << formatResultsRow(scaled(1.2, 1));
        }
    }
    const std::string exe = GRANULAR_FIT_EXE;
    ASSERT_EQ(std::system((exe + " " + (dir / "seed1.csv").string() + " " + (dir / "seed2.csv").string()
                           + " --average-packings --no-plots -o " + (dir / "averaged").string() + " 2>/dev/null").c_str()),
              0);
    ASSERT_EQ(std::system((exe + " " + (dir / "mean.csv").string() + " --no-plots -o " + (dir / "mean").string()
                           + " 2>/dev/null").c_str()),
              0);
    const auto constants = [&dir](const std::string& name) {
        std::ifstream in(dir / name / "granularRheologyCoeffs");
        return constantsFromDictionary(parseCoeffsDictionary(in, name), name);
    };
    const ModelConstants averaged = constants("averaged"), mean = constants("mean");
    EXPECT_NEAR(averaged.phiC, mean.phiC, 1e-9);
    for (double ModelConstants::*alpha : {&ModelConstants::alphaQS, &ModelConstants::alphaInt, &ModelConstants::alphaInert})
    {
        EXPECT_NEAR(averaged.*alpha / (mean.*alpha), 1.0, 1e-6);
    }
    const std::string header = readText(dir / "averaged" / "granularRheologyCoeffs");
    EXPECT_NE(header.find("(" + std::to_string(2 * states.rows.size()) + " runs, packings averaged: "
                          + std::to_string(states.rows.size()) + " states)"),
              std::string::npos)
        << header;
    fs::remove_all(dir);
}
