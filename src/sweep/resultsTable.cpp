#include "resultsTable.hpp"

#include "resultsCsv.hpp"
#include "sweepPlan.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace granular::sweep
{

namespace
{
[[noreturn]] void systemError(const std::string& what, const std::string& path)
{
    throw std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

void writeAll(int fd, const std::string& text, const std::string& path)
{
    const ssize_t written = ::write(fd, text.data(), text.size());
    if (written != static_cast<ssize_t>(text.size())) systemError("cannot append to", path);
}

void createWithHeader(const std::string& path)
{
    const std::string tmp = path + ".tmp";
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) systemError("cannot create", tmp);
    writeAll(fd, fit::resultsHeader(), tmp);
    if (::fsync(fd) != 0 || ::close(fd) != 0) systemError("cannot write", tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) systemError("cannot rename into", path);
}

std::string fileText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

ResultsTable::ResultsTable(const std::string& path) : path_(path)
{
    struct stat st{};
    if (::stat(path.c_str(), &st) != 0) createWithHeader(path);
    fd_ = ::open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);  // engines must not inherit the lock
    if (fd_ < 0) systemError("cannot open", path);
    try
    {
        load();
    }
    catch (...)
    {
        ::close(fd_);
        throw;
    }
}

void ResultsTable::load()
{
    const std::string& path = path_;
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
    {
        throw std::runtime_error(path + " is being written by another granularSweep (locked)");
    }

    std::string text = fileText(path);
    if (!text.empty() && text.back() != '\n')
    {
        const auto lastNewline = text.rfind('\n');
        const std::size_t keep = lastNewline == std::string::npos ? 0 : lastNewline + 1;
        if (::ftruncate(fd_, static_cast<off_t>(keep)) != 0) systemError("cannot cut the torn last line of", path);
        text.resize(keep);
        repaired_ = true;
    }
    if (text.empty())
    {
        writeAll(fd_, fit::resultsHeader(), path);
        text = fit::resultsHeader();
    }
    if (text.compare(0, fit::resultsHeader().size(), fit::resultsHeader()) != 0)
    {
        throw std::runtime_error(path + ": the header differs from this version's results table; use a new file");
    }
    std::istringstream in(text);
    for (const fit::StateRow& row : fit::readResults(in, path).rows) keys_.insert(rowKey(row));
}

ResultsTable::~ResultsTable()
{
    if (fd_ >= 0) ::close(fd_);  // releases the lock
}

void ResultsTable::append(const fit::StateRow& row)
{
    writeAll(fd_, fit::formatResultsRow(row), path_);
    if (::fsync(fd_) != 0) systemError("cannot sync", path_);
    keys_.insert(rowKey(row));
}

}  // namespace granular::sweep
