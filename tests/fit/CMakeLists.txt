include(GoogleTest)
add_executable(granularFitTests
    syntheticData.cpp
    levenbergMarquardtTest.cpp
    rheologyFitTest.cpp
    badDataTest.cpp
    outputTest.cpp
    granularFitCliTest.cpp
)
target_link_libraries(granularFitTests PRIVATE granularFit GTest::gtest_main)
add_dependencies(granularFitTests granularFitApp)
target_compile_definitions(granularFitTests PRIVATE GRANULAR_FIT_EXE="$<TARGET_FILE:granularFitApp>")
gtest_discover_tests(granularFitTests)
