# The command line only; the sweep engine is src/sweep (granularSweepCore).
add_executable(granularSweep granularSweep.cpp)
target_link_libraries(granularSweep PRIVATE granularSweepCore CLI11::CLI11)
