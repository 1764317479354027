#include "levenbergMarquardt.hpp"

#include "fitDataError.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace granular::fit
{

namespace
{
// The problem in the search coordinates u (log x for positive parameters).
struct SearchSpace
{
    const LeastSquaresProblem& problem;

    Eigen::VectorXd toSearch(const Eigen::VectorXd& x) const
    {
        Eigen::VectorXd u = x;
        for (int i = 0; i < u.size(); ++i)
        {
            if (problem.positive[i]) u[i] = std::log(x[i]);
        }
        return u;
    }

    Eigen::VectorXd toParameters(const Eigen::VectorXd& u) const
    {
        Eigen::VectorXd x = u;
        for (int i = 0; i < x.size(); ++i)
        {
            if (problem.positive[i]) x[i] = std::exp(u[i]);
        }
        return x;
    }

    // Residuals, or an empty vector where they cannot be evaluated.
    Eigen::VectorXd residuals(const Eigen::VectorXd& u) const
    {
        try
        {
            Eigen::VectorXd r = problem.residuals(toParameters(u));
            if (!r.allFinite()) return {};
            return r;
        }
        catch (const std::invalid_argument&)
        {
            return {};
        }
    }

    Eigen::MatrixXd jacobian(const Eigen::VectorXd& u, const Eigen::VectorXd& r) const
    {
        Eigen::MatrixXd J(r.size(), u.size());
        for (int j = 0; j < u.size(); ++j)
        {
            const double h = 1e-6 * std::max(1.0, std::fabs(u[j]));
            Eigen::VectorXd up = u, down = u;
            up[j] += h;
            down[j] -= h;
            const Eigen::VectorXd rUp = residuals(up), rDown = residuals(down);
            if (rUp.size() == r.size() && rDown.size() == r.size()) J.col(j) = (rUp - rDown) / (2.0 * h);
            else if (rUp.size() == r.size()) J.col(j) = (rUp - r) / h;
            else if (rDown.size() == r.size()) J.col(j) = (r - rDown) / h;
            else J.col(j).setZero();
        }
        return J;
    }
};

void requireWellPosedProblem(const LeastSquaresProblem& p)
{
    const auto n = static_cast<std::size_t>(p.initial.size());
    if (p.names.size() != n || p.positive.size() != n || !p.residuals)
    {
        throw std::logic_error("LeastSquaresProblem: names, initial, positive and residuals must describe the same parameters");
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (p.positive[i] && !(p.initial[i] > 0.0))
        {
            throw std::logic_error("LeastSquaresProblem: initial " + p.names[i] + " must be positive");
        }
    }
}

std::string joinedNames(const std::vector<std::string>& names)
{
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}
}  // namespace

int LeastSquaresResult::indexOf(const std::string& name) const
{
    const auto at = std::find(names.begin(), names.end(), name);
    if (at == names.end()) throw std::out_of_range("no fitted parameter named " + name);
    return static_cast<int>(at - names.begin());
}

double LeastSquaresResult::value(const std::string& name) const { return values[indexOf(name)]; }

double LeastSquaresResult::standardError(const std::string& name) const { return standardErrors[indexOf(name)]; }

LeastSquaresResult levenbergMarquardt(const LeastSquaresProblem& problem, const LeastSquaresSettings& settings)
{
    requireWellPosedProblem(problem);
    const SearchSpace space{problem};
    const int n = static_cast<int>(problem.initial.size());

    Eigen::VectorXd u = space.toSearch(problem.initial);
    Eigen::VectorXd r = space.residuals(u);
    if (r.size() == 0)
    {
        throw FitDataError("the residuals of the fit of " + joinedNames(problem.names)
                           + " are not finite at the initial guess (non-positive or NaN data?)");
    }
    const int m = static_cast<int>(r.size());
    if (m <= n)
    {
        std::ostringstream os;
        os << "too few points: fitting " << n << " parameters (" << joinedNames(problem.names) << ") needs more than "
           << n << " data points, got " << m;
        throw FitDataError(os.str());
    }

    LeastSquaresResult result;
    double cost = r.squaredNorm();
    double damping = settings.initialDamping;
    Eigen::MatrixXd J = space.jacobian(u, r);
    for (result.iterations = 0; result.iterations < settings.maxIterations && !result.converged; ++result.iterations)
    {
        const Eigen::MatrixXd A = J.transpose() * J;
        const Eigen::VectorXd g = J.transpose() * r;
        const Eigen::VectorXd scale = A.diagonal().cwiseMax(1e-12 * std::max(1.0, A.diagonal().maxCoeff()));
        bool accepted = false;
        while (!accepted && damping < 1e16)
        {
            Eigen::MatrixXd damped = A;
            damped.diagonal() += damping * scale;
            const Eigen::VectorXd step = damped.ldlt().solve(-g);
            const Eigen::VectorXd trial = u + step;
            const Eigen::VectorXd rTrial = space.residuals(trial);
            const double trialCost = rTrial.size() == m ? rTrial.squaredNorm() : std::numeric_limits<double>::infinity();
            if (trialCost <= cost)
            {
                accepted = true;
                const bool smallStep = step.norm() <= settings.relativeStepTolerance * (u.norm() + settings.relativeStepTolerance);
                const bool smallGain = cost - trialCost <= settings.relativeCostTolerance * std::max(cost, 1e-300);
                u = trial;
                r = rTrial;
                cost = trialCost;
                damping = std::max(damping / 3.0, 1e-15);
                J = space.jacobian(u, r);
                result.converged = smallStep || smallGain;
            }
            else
            {
                damping *= 4.0;
            }
        }
        if (!accepted) result.converged = true;  // no downhill step at any damping: at the minimum to rounding
    }

    // Identifiability: every parameter must move the residuals independently.
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
    const Eigen::VectorXd sv = svd.singularValues();
    if (sv.size() == 0 || !(sv[sv.size() - 1] > 1e-10 * sv[0]))
    {
        // The parameters with the largest weight in the null direction.
        const Eigen::VectorXd nullDirection = svd.matrixV().col(n - 1).cwiseAbs();
        std::vector<std::string> involved;
        for (int i = 0; i < n; ++i)
        {
            if (nullDirection[i] > 0.3) involved.push_back(problem.names[i]);
        }
        throw FitDataError("the data do not determine " + joinedNames(involved)
                           + " independently (singular Jacobian): add states that vary what they describe");
    }

    result.names = problem.names;
    result.values = space.toParameters(u);
    result.residuals = r;
    result.residualSumOfSquares = cost;
    result.points = m;
    result.degreesOfFreedom = m - n;
    result.residualVariance = cost / (m - n);
    const Eigen::MatrixXd searchCovariance = result.residualVariance * (J.transpose() * J).inverse();
    Eigen::VectorXd dxdu = Eigen::VectorXd::Ones(n);
    for (int i = 0; i < n; ++i)
    {
        if (problem.positive[i]) dxdu[i] = result.values[i];
    }
    result.covariance = dxdu.asDiagonal() * searchCovariance * dxdu.asDiagonal();
    result.standardErrors = result.covariance.diagonal().cwiseSqrt();
    return result;
}

}  // namespace granular::fit
