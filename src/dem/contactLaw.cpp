#include "contactLaw.hpp"

#include <cmath>
#include <stdexcept>

namespace dem {

namespace {
constexpr double pi = 3.14159265358979323846;
}

ContactModel parseContactModel(const std::string& name)
{
    if (name == "hooke") return ContactModel::hooke;
    if (name == "hertz") return ContactModel::hertz;
    throw std::invalid_argument("unknown contact law '" + name + "' (allowed: hooke, hertz)");
}

const char* contactModelName(ContactModel model)
{
    return model == ContactModel::hertz ? "hertz" : "hooke";
}

double dampingFromRestitution(double restitution, double kn, double meff)
{
    // Invert e = exp(-g pi / sqrt(4k/m - g^2)) for g:  g^2 = 4k/m a^2/(pi^2+a^2), a = -ln e.
    const double a = -std::log(restitution);
    return 2.0 * a * std::sqrt(kn / meff) / std::sqrt(pi * pi + a * a);
}

double collisionTime(double kn, double gammaN, double meff)
{
    // Half period of the damped oscillator m x'' + m g x' + k x = 0.
    return pi / std::sqrt(kn / meff - 0.25 * gammaN * gammaN);
}

} // namespace dem
