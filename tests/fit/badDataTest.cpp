#include "criticalVolumeFraction.hpp"
#include "fitDataError.hpp"
#include "resultsCsv.hpp"
#include "rheologyFit.hpp"
#include "syntheticData.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace granular;
using namespace granular::fit;

namespace
{
// The message of the FitDataError that f throws ("" if none).
template <class F>
std::string dataError(F f)
{
    try
    {
        f();
    }
    catch (const FitDataError& e)
    {
        return e.what();
    }
    return "";
}

#define EXPECT_MENTIONS(message, text) \
    EXPECT_NE((message).find(text), std::string::npos) << "message: '" << (message) << "' lacks '" << (text) << "'"

DataSet paperStates(const test::SyntheticDesign& design = {})
{
    return test::syntheticStates(0.5, tableII(0.5), design);
}
}  // namespace

TEST(BadData, NanCellNamesFileLineAndColumn)
{
    std::istringstream csv("mu,phi,gammaHat,pHat,eta\n0.5,0.58,1e-3,1e-4,0.4\n0.5,nan,1e-3,1e-4,0.4\n");
    const std::string what = dataError([&] { readResults(csv, "runs.csv"); });
    EXPECT_MENTIONS(what, "runs.csv:3");
    EXPECT_MENTIONS(what, "column 'phi'");
    EXPECT_MENTIONS(what, "not finite");
}

TEST(BadData, MissingRequiredColumnIsNamed)
{
    std::istringstream csv("mu,phi,pHat\n0.5,0.58,1e-4\n");
    const std::string what = dataError([&] { readResults(csv, "runs.csv"); });
    EXPECT_MENTIONS(what, "'gammaHat'");
    EXPECT_MENTIONS(what, "missing");
}

TEST(BadData, WrongFieldCountAndTextInNumberColumn)
{
    std::istringstream shortRow("mu,phi,gammaHat,pHat\n0.5,0.58,1e-3\n");
    EXPECT_MENTIONS(dataError([&] { readResults(shortRow, "a.csv"); }), "a.csv:2: 3 fields, the header has 4");
    std::istringstream text("mu,phi,gammaHat,pHat\n0.5,0.58,fast,1e-4\n");
    EXPECT_MENTIONS(dataError([&] { readResults(text, "b.csv"); }), "'fast' is not a number");
}

TEST(BadData, NanRowInMemoryIsRejectedByTheFit)
{
    DataSet data = paperStates();
    data.rows[4].pHat = std::nan("");
    const std::string what = dataError([&] { fitRheology(data, {}); });
    EXPECT_MENTIONS(what, "synthetic:5");
    EXPECT_MENTIONS(what, "'pHat' is not finite");
}

TEST(BadData, SingleVolumeFraction)
{
    test::SyntheticDesign design;
    design.phiOffsets = {0.01};
    const std::string what = dataError([&] { fitRheology(paperStates(design), {}); });
    EXPECT_MENTIONS(what, "a single volume fraction");
}

TEST(BadData, NoStateAboveOrBelowPhiC)
{
    test::SyntheticDesign below;
    below.phiOffsets = {-0.05, -0.03, -0.01};
    EXPECT_MENTIONS(dataError([&] { fitRheology(paperStates(below), {}); }), "no isochore (two or more shear rates) on the quasi-static side");
    test::SyntheticDesign above;
    above.phiOffsets = {0.01, 0.03};
    EXPECT_MENTIONS(dataError([&] { fitRheology(paperStates(above), {}); }), "on the inertial side");
}

TEST(BadData, FewerPointsThanParameters)
{
    test::SyntheticDesign design;
    design.phiOffsets = {-0.03, 0.03};
    design.rates = {1e-5};
    // Two states, one rate: the isochores cannot be classified, then nothing to fit.
    const std::string what = dataError([&] { fitRheology(paperStates(design), {}); });
    EXPECT_FALSE(what.empty());
    design.rates = {1e-5, 1e-4};  // four states for four separatrix parameters
    EXPECT_MENTIONS(dataError([&] { fitRheology(paperStates(design), {}); }), "needs more than 4 data points, got 4");
}

TEST(BadData, NoSlowStateForTheHardParticleLaw)
{
    test::SyntheticDesign design;
    design.rates = {1e-3, 1e-2, 1e-1};
    RheologyFitSettings settings;
    settings.stressRatio.hardRateMax = 1e-4;
    const std::string what = dataError([&] { fitRheology(paperStates(design), settings); });
    EXPECT_MENTIONS(what, "no state with gammaHat <= 0.0001");
}

TEST(BadData, MissingEtaInSomeRowsIsNamed)
{
    DataSet data = paperStates();
    data.rows[7].eta = std::nan("");
    const std::string what = dataError([&] { fitRheology(data, {}); });
    EXPECT_MENTIONS(what, "synthetic:8");
    EXPECT_MENTIONS(what, "'eta'");
}

TEST(BadData, FluctuationPeakAtTheEdgeIsReportedNotGuessed)
{
    test::SyntheticDesign design;
    design.peakOffset = 0.2;  // far above every state: sigma_p/p grows to the end
    const FrictionFit f = fitRheology(paperStates(design), {}).friction(0.5);
    EXPECT_FALSE(f.hasPeak);
    EXPECT_MENTIONS(f.peakProblem, "no interior peak");
}

TEST(BadData, FlatFluctuationsGiveNoPeakRatherThanAFarVertex)
{
    test::SyntheticDesign design;
    design.peakWidth = 10.0;  // sigma_p/p practically constant: only noise
    const FrictionFit f = fitRheology(paperStates(design), {}).friction(0.5);
    if (f.hasPeak)
    {
        // A peak may still be resolved from noise, but then inside the states used.
        EXPECT_GT(f.peak.phiPeak, 0.587 - 0.06);
        EXPECT_LT(f.peak.phiPeak, 0.587 + 0.05);
    }
    else
    {
        EXPECT_FALSE(f.peakProblem.empty());
    }
}
