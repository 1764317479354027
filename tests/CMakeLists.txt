# Every folder here with a CMakeLists.txt is one test suite.
add_all_subdirectories()
