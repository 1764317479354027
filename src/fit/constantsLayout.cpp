#include "constantsLayout.hpp"

#include "fitDataError.hpp"

#include <cmath>
#include <sstream>

namespace granular::fit
{

ModelConstants notFitted()
{
    ModelConstants c;
    for (const char* name : modelConstantNames) *constantByName(c, name) = missing;
    return c;
}

std::string perFrictionName(const std::string& name, double mu)
{
    std::ostringstream os;
    os << name << "[mu=" << mu << "]";
    return os.str();
}

int frictionIndex(const std::vector<double>& frictions, double mu)
{
    for (std::size_t k = 0; k < frictions.size(); ++k)
    {
        if (std::fabs(frictions[k] - mu) <= 1e-9) return static_cast<int>(k);
    }
    std::ostringstream os;
    os << "no fitted constants for mu = " << mu;
    throw FitDataError(os.str());
}

ConstantsLayout::ConstantsLayout(std::vector<FreeConstant> constants, std::vector<double> frictions)
    : frictions_(std::move(frictions))
{
    for (const FreeConstant& c : constants)
    {
        if (!c.perFriction)
        {
            names_.push_back(c.name);
            slots_.push_back({c.member, -1});
            continue;
        }
        for (std::size_t k = 0; k < frictions_.size(); ++k)
        {
            names_.push_back(perFrictionName(c.name, frictions_[k]));
            slots_.push_back({c.member, static_cast<int>(k)});
        }
    }
}

Eigen::VectorXd ConstantsLayout::initial(const std::vector<ModelConstants>& start) const
{
    Eigen::VectorXd x(slots_.size());
    for (std::size_t i = 0; i < slots_.size(); ++i)
    {
        x[i] = start[std::max(0, slots_[i].friction)].*slots_[i].member;
    }
    return x;
}

void ConstantsLayout::apply(const Eigen::VectorXd& x, std::vector<ModelConstants>& constants) const
{
    for (std::size_t i = 0; i < slots_.size(); ++i)
    {
        const Slot& s = slots_[i];
        for (std::size_t k = 0; k < constants.size(); ++k)
        {
            if (s.friction < 0 || s.friction == static_cast<int>(k)) constants[k].*s.member = x[i];
        }
    }
}

void ConstantsLayout::applyErrors(const LeastSquaresResult& fit, std::vector<ModelConstants>& errors) const
{
    apply(fit.standardErrors, errors);
}

LeastSquaresResult fitConstants(const ConstantsLayout& layout, const DataSet& data, const StateResidual& residual,
                                std::vector<ModelConstants>& constants, std::vector<ModelConstants>& errors)
{
    std::vector<int> rowFriction;
    for (const StateRow& row : data.rows) rowFriction.push_back(frictionIndex(layout.frictions(), row.mu));
    LeastSquaresProblem problem;
    problem.names = layout.names();
    problem.initial = layout.initial(constants);
    problem.positive = layout.positive();
    problem.residuals = [&](const Eigen::VectorXd& x) {
        std::vector<ModelConstants> trial = constants;
        layout.apply(x, trial);
        Eigen::VectorXd r(data.rows.size());
        for (std::size_t i = 0; i < data.rows.size(); ++i) r[i] = residual(data.rows[i], trial[rowFriction[i]]);
        return r;
    };
    LeastSquaresResult fit = levenbergMarquardt(problem);
    layout.apply(fit.values, constants);
    layout.applyErrors(fit, errors);
    return fit;
}

}  // namespace granular::fit
