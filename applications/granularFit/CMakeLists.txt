# The target is granularFitApp because the library (src/fit) is granularFit;
# the executable is still called granularFit.
add_executable(granularFitApp granularFit.cpp)
target_link_libraries(granularFitApp PRIVATE granularFit CLI11::CLI11)
set_target_properties(granularFitApp PROPERTIES OUTPUT_NAME granularFit)
target_compile_definitions(granularFitApp PRIVATE
    GRANULAR_FIT_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plotFit.py"
    GRANULAR_FIT_VERSION="${PROJECT_VERSION}")
