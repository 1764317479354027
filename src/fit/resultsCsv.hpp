#ifndef GRANULAR_FIT_RESULTS_CSV_HPP
#define GRANULAR_FIT_RESULTS_CSV_HPP

#include "dataSet.hpp"

#include <istream>
#include <string>
#include <vector>

namespace granular::fit
{

// The results table shared by granularSweep (writer) and granularFit (reader):
// comma separated, one header line naming the columns, one state per line,
// '#' lines are comments. Columns may come in any order; unknown ones are
// ignored. Required: mu, phi, gammaHat, pHat. An empty cell is "not
// measured"; a cell that is not a finite number is an error.

// Column names in the order the writer uses.
const std::vector<std::string>& resultsColumns();

// The header line, with trailing newline.
std::string resultsHeader();

// One row, with trailing newline (strings have ',' and newlines replaced).
std::string formatResultsRow(const StateRow& row);

// Throws FitDataError naming the source, line and column of the first bad cell
// or the missing required column. With requireResults = false only the state
// columns mu, phi, gammaHat are required (a list of states still to run).
DataSet readResults(std::istream& in, const std::string& sourceName, bool requireResults = true);
DataSet readResultsFile(const std::string& path, bool requireResults = true);

}  // namespace granular::fit

#endif
