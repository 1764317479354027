#include "levenbergMarquardt.hpp"

#include "fitDataError.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace granular::fit;

namespace
{
struct LineData
{
    std::vector<double> x, y;
};

LineData noisyLine(int n, unsigned seed)
{
    std::mt19937 generator(seed);
    std::normal_distribution<double> normal(0.0, 0.1);
    LineData d;
    for (int i = 0; i < n; ++i)
    {
        d.x.push_back(0.3 * i);
        d.y.push_back(1.5 - 0.7 * d.x.back() + normal(generator));
    }
    return d;
}

LeastSquaresProblem lineProblem(const LineData& d)
{
    LeastSquaresProblem p;
    p.names = {"a", "b"};
    p.initial = Eigen::Vector2d(0.0, 0.0);
    p.positive = {false, false};
    p.residuals = [&d](const Eigen::VectorXd& v) {
        Eigen::VectorXd r(d.x.size());
        for (std::size_t i = 0; i < d.x.size(); ++i) r[i] = d.y[i] - (v[0] + v[1] * d.x[i]);
        return r;
    };
    return p;
}
}  // namespace

TEST(LevenbergMarquardt, StraightLineMatchesOrdinaryLeastSquaresFormulas)
{
    const LineData d = noisyLine(20, 7);
    const LeastSquaresResult fit = levenbergMarquardt(lineProblem(d));

    // Textbook closed form for y = a + b x.
    const double n = d.x.size();
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < d.x.size(); ++i)
    {
        sx += d.x[i];
        sy += d.y[i];
        sxx += d.x[i] * d.x[i];
        sxy += d.x[i] * d.y[i];
    }
    const double sxxc = sxx - sx * sx / n;
    const double b = (sxy - sx * sy / n) / sxxc;
    const double a = (sy - b * sx) / n;
    double rss = 0;
    for (std::size_t i = 0; i < d.x.size(); ++i) rss += std::pow(d.y[i] - a - b * d.x[i], 2);
    const double s2 = rss / (n - 2);
    EXPECT_TRUE(fit.converged);
    EXPECT_NEAR(fit.value("a"), a, 1e-8);
    EXPECT_NEAR(fit.value("b"), b, 1e-8);
    EXPECT_NEAR(fit.residualSumOfSquares, rss, 1e-10);
    EXPECT_NEAR(fit.standardError("b"), std::sqrt(s2 / sxxc), 1e-7);
    EXPECT_NEAR(fit.standardError("a"), std::sqrt(s2 * sxx / (n * sxxc)), 1e-7);
    EXPECT_EQ(fit.degreesOfFreedom, 18);
}

TEST(LevenbergMarquardt, PositiveParameterStaysPositiveAndErrorIsMappedBack)
{
    // y = A exp(-k x) with A, k searched in log space from a poor start.
    std::vector<double> x, y;
    for (int i = 0; i < 15; ++i)
    {
        x.push_back(0.2 * i);
        y.push_back(3.0 * std::exp(-1.7 * x.back()) * (1.0 + 0.01 * std::sin(3.0 * i)));
    }
    LeastSquaresProblem p;
    p.names = {"A", "k"};
    p.initial = Eigen::Vector2d(0.1, 20.0);
    p.positive = {true, true};
    p.residuals = [&](const Eigen::VectorXd& v) {
        Eigen::VectorXd r(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) r[i] = y[i] - v[0] * std::exp(-v[1] * x[i]);
        return r;
    };
    const LeastSquaresResult fit = levenbergMarquardt(p);
    EXPECT_NEAR(fit.value("A"), 3.0, 0.05);
    EXPECT_NEAR(fit.value("k"), 1.7, 0.05);
    // Delta method: the natural-space error is A times the log-space error, so it
    // must agree with a direct finite-difference Jacobian in (A, k).
    Eigen::MatrixXd J(x.size(), 2);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        const double e = std::exp(-fit.value("k") * x[i]);
        J(i, 0) = -e;
        J(i, 1) = fit.value("A") * x[i] * e;
    }
    const Eigen::MatrixXd direct = fit.residualVariance * (J.transpose() * J).inverse();
    EXPECT_NEAR(fit.standardError("A"), std::sqrt(direct(0, 0)), 1e-4 * std::sqrt(direct(0, 0)));
    EXPECT_NEAR(fit.standardError("k"), std::sqrt(direct(1, 1)), 1e-4 * std::sqrt(direct(1, 1)));
}

TEST(LevenbergMarquardt, TooFewPointsSaysHowManyAreNeeded)
{
    const LineData d = noisyLine(2, 1);
    try
    {
        levenbergMarquardt(lineProblem(d));
        FAIL() << "two points cannot determine a line with an error estimate";
    }
    catch (const FitDataError& e)
    {
        EXPECT_NE(std::string(e.what()).find("needs more than 2 data points, got 2"), std::string::npos) << e.what();
    }
}

TEST(LevenbergMarquardt, UndeterminedParametersAreNamed)
{
    const LineData d = noisyLine(10, 3);
    LeastSquaresProblem p;
    p.names = {"a", "b", "c"};
    p.initial = Eigen::Vector3d(0.0, 1.0, 1.0);
    p.positive = {false, false, false};
    p.residuals = [&d](const Eigen::VectorXd& v) {  // only b + c enters
        Eigen::VectorXd r(d.x.size());
        for (std::size_t i = 0; i < d.x.size(); ++i) r[i] = d.y[i] - (v[0] + (v[1] + v[2]) * d.x[i]);
        return r;
    };
    try
    {
        levenbergMarquardt(p);
        FAIL() << "b and c are not separately determined";
    }
    catch (const FitDataError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("b, c"), std::string::npos) << what;
        EXPECT_EQ(what.find("a,"), std::string::npos) << what;
    }
}
