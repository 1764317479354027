#include "coeffsDictionary.hpp"

#include "fitDataError.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace granular::fit
{

void writeCoeffsDictionary(std::ostream& out, const ModelConstants& values, const ModelConstants& errors,
                           const std::vector<std::string>& headerLines)
{
    for (const std::string& line : headerLines) out << "// " << line << "\n";
    out << "// Standard errors (1 sigma, from the Jacobian of the fit) follow each entry; 'fixed' = not fitted.\n\n";
    for (const char* name : modelConstantNames)
    {
        char line[160];
        const double error = constantByName(errors, name);
        char comment[48];
        if (std::isfinite(error)) std::snprintf(comment, sizeof comment, "// +- %.3g", error);
        else std::snprintf(comment, sizeof comment, "// fixed");
        std::snprintf(line, sizeof line, "%-14s %.8g; %s\n", name, constantByName(values, name), comment);
        out << line;
    }
}

std::map<std::string, double> parseCoeffsDictionary(std::istream& in, const std::string& sourceName)
{
    std::map<std::string, double> entries;
    std::string line;
    for (int lineNumber = 1; std::getline(in, line); ++lineNumber)
    {
        const auto comment = line.find("//");
        if (comment != std::string::npos) line.erase(comment);
        std::istringstream fields(line);
        std::string name, value;
        if (!(fields >> name) || name[0] == '#') continue;
        std::getline(fields, value, ';');
        char* end = nullptr;
        const double number = std::strtod(value.c_str(), &end);
        if (end == value.c_str() || line.find(';') == std::string::npos)
        {
            throw FitDataError(sourceName + ":" + std::to_string(lineNumber) + ": entry '" + name + "' is not 'name value;'");
        }
        entries[name] = number;
    }
    return entries;
}

ModelConstants constantsFromDictionary(const std::map<std::string, double>& entries, const std::string& sourceName)
{
    ModelConstants c = tableII(0.5);
    for (const char* required : {"phiC", "etaS", "alphaQS"})
    {
        if (!entries.count(required)) throw FitDataError(sourceName + ": entry '" + required + "' is missing");
    }
    for (const auto& [name, value] : entries)
    {
        double* member = constantByName(c, name.c_str());
        if (member) *member = value;
        else throw FitDataError(sourceName + ": unknown entry '" + name + "' (not a model constant)");
    }
    return c;
}

}  // namespace granular::fit
