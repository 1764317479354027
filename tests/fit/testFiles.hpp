#ifndef GRANULAR_FIT_TESTS_TEST_FILES_HPP
#define GRANULAR_FIT_TESTS_TEST_FILES_HPP

// Files of the command-line tests: a whole file as text, and an empty
// directory of this process under the system's temporary directory.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace granular::fit::test
{

inline std::string readText(const std::filesystem::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::filesystem::path freshDirectory(const std::string& name)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace granular::fit::test

#endif
