include(GoogleTest)
add_executable(granularFitTests
    syntheticData.cpp
    levenbergMarquardtTest.cpp
    rheologyFitTest.cpp
    badDataTest.cpp
    outputTest.cpp
)
target_link_libraries(granularFitTests PRIVATE granularFit GTest::gtest_main)
gtest_discover_tests(granularFitTests)
