# Fitting the model constants to DEM results (issue 4): Levenberg-Marquardt on
# Eigen; every model evaluation goes through the constitutive core.
add_library(granularFit STATIC
    dataSet.cpp
    resultsCsv.cpp
    levenbergMarquardt.cpp
    constantsLayout.cpp
    criticalVolumeFraction.cpp
    pressureLawFit.cpp
    stressRatioFit.cpp
    wellPosedness.cpp
    coeffsDictionary.cpp
    rheologyFit.cpp
    fitJson.cpp
    markdownReport.cpp
    prediction.cpp
    validation.cpp
)
target_include_directories(granularFit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granularFit PUBLIC granularRheology Eigen3::Eigen nlohmann_json::nlohmann_json)
