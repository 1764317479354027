#ifndef GRANULAR_FIT_MARKDOWN_REPORT_HPP
#define GRANULAR_FIT_MARKDOWN_REPORT_HPP

#include "rheologyFit.hpp"
#include "wellPosedness.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace granular::fit
{

// The Markdown report: phiC by both estimates beside the paper's Table I, the
// fitted constants beside Table II with standard errors, fit statistics, the
// well-posedness and rate-weakening ranges of the reported friction, and the
// plots (PNG file names relative to the report) if any.
void writeMarkdownReport(std::ostream& out, const RheologyFit& fit, double reportMu, const WellPosedness& wellPosedness,
                         const std::vector<std::string>& plots);

// "0.587 ± 0.0012" with the value rounded to the error's second significant digit.
std::string withError(double value, double error);

}  // namespace granular::fit

#endif
