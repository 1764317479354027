# Every folder here with a CMakeLists.txt is one command-line tool.
add_all_subdirectories()
