#ifndef GRANULAR_FIT_COEFFS_DICTIONARY_HPP
#define GRANULAR_FIT_COEFFS_DICTIONARY_HPP

#include "modelConstants.hpp"

#include <istream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace granular::fit
{

// The OpenFOAM dictionary fragment `granularRheologyCoeffs`: one `name value;`
// line per ModelConstants entry (entry names exactly as the struct's members),
// for inclusion with
//   ChialvoSunSundaresanCoeffs { d 1e-3; rhoS 2500; k 7e7; #include "granularRheologyCoeffs" }
// A header of // comments says where the numbers came from; each line carries
// its standard error as a comment ("fixed" where the constant was not fitted).

// The entry names are the core's modelConstantNames (access by constantByName).

void writeCoeffsDictionary(std::ostream& out, const ModelConstants& values, const ModelConstants& standardErrors,
                           const std::vector<std::string>& headerLines);

// Reads `name value;` entries back (comments, blank lines and #include lines
// are skipped). Throws FitDataError naming the line of a malformed entry.
std::map<std::string, double> parseCoeffsDictionary(std::istream& in, const std::string& sourceName);

// The constants of a parsed dictionary; phiC, etaS and alphaQS are required,
// the rest default to Table II. Throws FitDataError for a missing or unknown entry.
ModelConstants constantsFromDictionary(const std::map<std::string, double>& entries, const std::string& sourceName);

}  // namespace granular::fit

#endif
