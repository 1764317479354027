#include "invalidParameter.hpp"

#include <cmath>
#include <sstream>

namespace granular
{

namespace
{
std::string message(const std::string& name, double value, const std::string& allowedRange)
{
    std::ostringstream os;
    os << "invalid " << name << " = " << value << ": allowed range is " << allowedRange;
    return os.str();
}
}  // namespace

InvalidParameter::InvalidParameter(const std::string& name, double value, const std::string& allowedRange)
    : std::invalid_argument(message(name, value, allowedRange)), name_(name), value_(value), allowedRange_(allowedRange)
{
}

void requirePositive(const char* name, double value)
{
    if (!(value > 0.0) || std::isinf(value)) throw InvalidParameter(name, value, "(0, inf)");
}

void requireNonNegative(const char* name, double value)
{
    if (!(value >= 0.0) || std::isinf(value)) throw InvalidParameter(name, value, "[0, inf)");
}

void requireInRange(const char* name, double value, double lower, double upper)
{
    if (!(value >= lower && value <= upper))
    {
        std::ostringstream range;
        range << "[" << lower << ", " << upper << "]";
        throw InvalidParameter(name, value, range.str());
    }
}

}  // namespace granular
