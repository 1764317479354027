#ifndef GRANULAR_INVALID_PARAMETER_HPP
#define GRANULAR_INVALID_PARAMETER_HPP

#include <stdexcept>
#include <string>

namespace granular
{

// Thrown for an argument or constant outside its allowed range. Carries the
// parameter's name and the range as text so that callers (the OpenFOAM model,
// the command-line tools) can report them in their own terms.
class InvalidParameter : public std::invalid_argument
{
public:
    InvalidParameter(const std::string& name, double value, const std::string& allowedRange);

    const std::string& name() const { return name_; }
    double value() const { return value_; }
    const std::string& allowedRange() const { return allowedRange_; }

private:
    std::string name_;
    double value_;
    std::string allowedRange_;
};

// Range checks used by every validating function: throw InvalidParameter naming
// the parameter when the value is NaN or outside the range.
void requirePositive(const char* name, double value);       // value > 0
void requireNonNegative(const char* name, double value);    // value >= 0
void requireInRange(const char* name, double value, double lower, double upper);  // [lower, upper]

}  // namespace granular

#endif
