# The sweep logic is a library so that tests/fit can drive it with a fake engine.
add_library(granularSweepCore STATIC sweepPlan.cpp resultsTable.cpp engineRun.cpp sweep.cpp)
target_include_directories(granularSweepCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granularSweepCore PUBLIC granularFit nlohmann_json::nlohmann_json)

add_executable(granularSweep granularSweep.cpp)
target_link_libraries(granularSweep PRIVATE granularSweepCore CLI11::CLI11)
