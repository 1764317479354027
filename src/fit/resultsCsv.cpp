#include "resultsCsv.hpp"

#include "fitDataError.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace granular::fit
{

namespace
{
struct NumberColumn
{
    const char* name;
    double StateRow::*member;
    bool required;
};

struct TextColumn
{
    const char* name;
    std::string StateRow::*member;
};

const NumberColumn numberColumns[] = {
    {"mu", &StateRow::mu, true},
    {"phi", &StateRow::phi, true},
    {"gammaHat", &StateRow::gammaHat, true},
    {"e", &StateRow::restitution, false},
    {"N", &StateRow::particles, false},
    {"strain", &StateRow::strain, false},
    {"seed", &StateRow::seed, false},
    {"dt", &StateRow::dt, false},
    {"steps", &StateRow::steps, false},
    {"wallTime", &StateRow::wallTime, false},
    {"pHat", &StateRow::pHat, true},
    {"pHatErr", &StateRow::pHatErr, false},
    {"tauHat", &StateRow::tauHat, false},
    {"tauHatErr", &StateRow::tauHatErr, false},
    {"eta", &StateRow::eta, false},
    {"etaErr", &StateRow::etaErr, false},
    {"I", &StateRow::inertialNumber, false},
    {"Z", &StateRow::Z, false},
    {"ZErr", &StateRow::ZErr, false},
    {"sigmaPOverP", &StateRow::sigmaPOverP, false},
    {"overlap", &StateRow::overlap, false},
};

const TextColumn textColumns[] = {
    {"contact", &StateRow::contact},
    {"version", &StateRow::version},
};

std::vector<std::string> splitFields(const std::string& line)
{
    std::vector<std::string> fields;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
}

std::string trimmed(const std::string& s)
{
    const auto begin = s.find_first_not_of(" \t\r");
    if (begin == std::string::npos) return "";
    const auto end = s.find_last_not_of(" \t\r");
    return s.substr(begin, end - begin + 1);
}

std::string sanitized(std::string s)
{
    for (char& c : s)
    {
        if (c == ',' || c == '\n' || c == '\r') c = ';';
    }
    return s;
}

std::string formatNumber(double value)
{
    if (!std::isfinite(value)) return "";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", value);
    return buffer;
}

[[noreturn]] void badCell(const std::string& source, int line, const std::string& column, const std::string& what)
{
    std::ostringstream os;
    os << source << ":" << line << ": column '" << column << "': " << what;
    throw FitDataError(os.str());
}
}  // namespace

const std::vector<std::string>& resultsColumns()
{
    static const std::vector<std::string> columns = [] {
        std::vector<std::string> names;
        for (const NumberColumn& c : numberColumns) names.emplace_back(c.name);
        for (const TextColumn& c : textColumns) names.emplace_back(c.name);
        return names;
    }();
    return columns;
}

std::string resultsHeader()
{
    std::string header;
    for (const std::string& name : resultsColumns()) header += (header.empty() ? "" : ",") + name;
    return header + "\n";
}

std::string formatResultsRow(const StateRow& row)
{
    std::string line;
    for (const NumberColumn& c : numberColumns) line += (line.empty() ? "" : ",") + formatNumber(row.*c.member);
    for (const TextColumn& c : textColumns) line += "," + sanitized(row.*c.member);
    return line + "\n";
}

DataSet readResults(std::istream& in, const std::string& sourceName, bool requireResults)
{
    DataSet data{{}, sourceName};
    std::string line;
    int lineNumber = 0;
    std::vector<std::string> header;
    while (std::getline(in, line))
    {
        ++lineNumber;
        if (trimmed(line).empty() || trimmed(line)[0] == '#') continue;
        header = splitFields(line);
        for (std::string& name : header) name = trimmed(name);
        break;
    }
    if (header.empty()) throw FitDataError(sourceName + ": no header line (the results table is empty)");

    std::map<std::string, int> index;
    for (int i = 0; i < static_cast<int>(header.size()); ++i) index[header[i]] = i;
    auto required = [requireResults](const NumberColumn& c) {
        return c.required && (requireResults || c.member != &StateRow::pHat);
    };
    for (const NumberColumn& c : numberColumns)
    {
        if (required(c) && !index.count(c.name))
        {
            badCell(sourceName, lineNumber, c.name, "required column is missing from the header");
        }
    }

    while (std::getline(in, line))
    {
        ++lineNumber;
        if (trimmed(line).empty() || trimmed(line)[0] == '#') continue;
        const std::vector<std::string> fields = splitFields(line);
        if (fields.size() != header.size())
        {
            std::ostringstream os;
            os << sourceName << ":" << lineNumber << ": " << fields.size() << " fields, the header has "
               << header.size();
            throw FitDataError(os.str());
        }
        StateRow row;
        row.source = sourceName + ":" + std::to_string(lineNumber);
        for (const NumberColumn& c : numberColumns)
        {
            const auto at = index.find(c.name);
            if (at == index.end()) continue;
            const std::string cell = trimmed(fields[at->second]);
            if (cell.empty())
            {
                if (required(c)) badCell(sourceName, lineNumber, c.name, "empty, but the column is required");
                continue;
            }
            char* end = nullptr;
            const double value = std::strtod(cell.c_str(), &end);
            if (end == cell.c_str() || *end != '\0') badCell(sourceName, lineNumber, c.name, "'" + cell + "' is not a number");
            if (!std::isfinite(value)) badCell(sourceName, lineNumber, c.name, "'" + cell + "' is not finite (NaN or inf row)");
            row.*c.member = value;
        }
        for (const TextColumn& c : textColumns)
        {
            const auto at = index.find(c.name);
            if (at != index.end()) row.*c.member = trimmed(fields[at->second]);
        }
        data.rows.push_back(row);
    }
    return data;
}

DataSet readResultsFile(const std::string& path, bool requireResults)
{
    std::ifstream in(path);
    if (!in) throw FitDataError(path + ": cannot open the results table");
    return readResults(in, path, requireResults);
}

}  // namespace granular::fit
