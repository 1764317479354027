# The sweep engine (issue 4): plan of states, the atomic results table, the
# engine runs and the LAMMPS ingest. A library so that the granularSweep tool
# (applications/granularSweep) stays thin and tests/fit can drive it with a fake engine.
add_library(granularSweepCore STATIC sweepPlan.cpp resultsTable.cpp engineRun.cpp sweep.cpp lammpsIngest.cpp)
target_include_directories(granularSweepCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# dem: the LAMMPS ingest averages with the engine's own block statistics.
# PRIVATE on purpose: dem's PUBLIC -march=native must not reach the targets that
# use Eigen with libgranularFit (compiled without it): Eigen's alignment would
# differ between translation units (crashed the fit tests with a double free).
target_link_libraries(granularSweepCore PUBLIC granularFit nlohmann_json::nlohmann_json PRIVATE dem)
