#ifndef GRANULAR_FIT_LEVENBERG_MARQUARDT_HPP
#define GRANULAR_FIT_LEVENBERG_MARQUARDT_HPP

#include <Eigen/Dense>

#include <functional>
#include <string>
#include <vector>

namespace granular::fit
{

// A nonlinear least-squares problem: minimise |r(x)|^2 over the parameters x.
// Parameters flagged positive are searched in log x, so a step can never make
// them zero or negative; their standard errors are mapped back to x (delta
// method). The residual function may throw (e.g. a core function rejecting a
// trial constant) or return non-finite values: such a trial step is rejected.
struct LeastSquaresProblem
{
    std::vector<std::string> names;
    Eigen::VectorXd initial;
    std::vector<bool> positive;
    std::function<Eigen::VectorXd(const Eigen::VectorXd&)> residuals;
};

struct LeastSquaresSettings
{
    int maxIterations = 200;
    double relativeStepTolerance = 1e-10;
    double relativeCostTolerance = 1e-14;
    double initialDamping = 1e-3;
};

struct LeastSquaresResult
{
    std::vector<std::string> names;
    Eigen::VectorXd values;
    Eigen::VectorXd standardErrors;   // sqrt(diag(covariance))
    Eigen::MatrixXd covariance;       // s^2 (J^T J)^-1, J at the solution
    Eigen::VectorXd residuals;        // r at the solution
    double residualSumOfSquares = 0.0;
    double residualVariance = 0.0;    // s^2 = RSS / (m - n)
    int points = 0;                   // m
    int degreesOfFreedom = 0;         // m - n
    int iterations = 0;
    bool converged = false;

    int indexOf(const std::string& name) const;   // throws std::out_of_range
    double value(const std::string& name) const;
    double standardError(const std::string& name) const;
};

// Levenberg-Marquardt with Marquardt's diagonal scaling and a central
// finite-difference Jacobian. Throws FitDataError if there are not more
// residuals than parameters, if the residuals at the start are not finite, or
// if the data do not determine every parameter (rank-deficient Jacobian: the
// message names the parameters involved).
LeastSquaresResult levenbergMarquardt(const LeastSquaresProblem& problem, const LeastSquaresSettings& settings = {});

}  // namespace granular::fit

#endif
