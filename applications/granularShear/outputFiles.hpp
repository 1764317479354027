#pragma once
// Output files of granularShear. Every file is written to "<path>.tmp" and
// renamed into place when complete, so a reader never sees a half file.
#include "measurements.hpp"

#include <fstream>
#include <string>

namespace granularShear {

class TimeSeriesCsv {
public:
    explicit TimeSeriesCsv(const std::string& path); // empty path: disabled
    void write(const dem::Sample& s);
    void commit(); // flush and rename into place

private:
    std::string path_;
    std::ofstream out_;
};

// Writes `text` to path atomically (temp file + rename).
void writeFileAtomically(const std::string& path, const std::string& text);

} // namespace granularShear
