include(GoogleTest)
add_executable(granularFitTests
    syntheticData.cpp
    levenbergMarquardtTest.cpp
    rheologyFitTest.cpp
    badDataTest.cpp
    outputTest.cpp
    granularFitCliTest.cpp
    granularSweepTest.cpp
    validationTest.cpp
    pressureFitOptionsTest.cpp
    packingAverageTest.cpp
)
target_link_libraries(granularFitTests PRIVATE granularFit granularSweepCore GTest::gtest_main)
add_dependencies(granularFitTests granularFitApp granularSweep)
target_compile_definitions(granularFitTests PRIVATE
    GRANULAR_FIT_EXE="$<TARGET_FILE:granularFitApp>"
    GRANULAR_SWEEP_EXE="$<TARGET_FILE:granularSweep>")
gtest_discover_tests(granularFitTests)
