add_executable(granularShear granularShear.cpp outputFiles.cpp)
target_link_libraries(granularShear PRIVATE dem CLI11::CLI11 nlohmann_json::nlohmann_json)
# Commit at configure time (re-run cmake to refresh it).
execute_process(COMMAND git -C ${CMAKE_CURRENT_SOURCE_DIR} rev-parse --short HEAD
                OUTPUT_VARIABLE DEM_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
target_compile_definitions(granularShear PRIVATE
    DEM_VERSION="${PROJECT_VERSION}" DEM_GIT_HASH="${DEM_GIT_HASH}")
