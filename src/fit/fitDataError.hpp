#ifndef GRANULAR_FIT_FIT_DATA_ERROR_HPP
#define GRANULAR_FIT_FIT_DATA_ERROR_HPP

#include <stdexcept>
#include <string>

namespace granular::fit
{

// Thrown when the data cannot support a fit: unreadable or non-finite values,
// too few points for the parameters, a single volume fraction, no state on one
// side of phiC. The message says what is missing and, where it applies, which
// file, line and column.
class FitDataError : public std::runtime_error
{
public:
    explicit FitDataError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace granular::fit

#endif
