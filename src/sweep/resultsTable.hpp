#ifndef GRANULAR_SWEEP_RESULTS_TABLE_HPP
#define GRANULAR_SWEEP_RESULTS_TABLE_HPP

#include "dataSet.hpp"

#include <set>
#include <string>

namespace granular::sweep
{

// The results CSV of a sweep, open for appending finished states.
//  - A missing file is created with the header (written to a temporary file
//    and renamed, so the table is never seen without it).
//  - An existing file must have the same header; a last line without its
//    newline (a write cut by SIGKILL or a full disk) is cut off, so at most
//    that one state is lost and will be run again.
//  - Each row is appended with one write(2) on an O_APPEND descriptor followed
//    by fsync(2): a crash leaves the table with whole rows only.
//  - An exclusive flock(2) is held while the table is open, so two sweeps
//    cannot write the same table.
// Throws std::runtime_error naming the file on any failure.
class ResultsTable
{
public:
    explicit ResultsTable(const std::string& path);
    ~ResultsTable();
    ResultsTable(const ResultsTable&) = delete;
    ResultsTable& operator=(const ResultsTable&) = delete;

    bool finished(const std::string& key) const { return keys_.count(key) > 0; }
    std::size_t rows() const { return keys_.size(); }
    bool repaired() const { return repaired_; }   // a torn last line was cut off on opening

    void append(const fit::StateRow& row);

private:
    void load();

    std::string path_;
    int fd_ = -1;
    bool repaired_ = false;
    std::set<std::string> keys_;
};

}  // namespace granular::sweep

#endif
