add_executable(granularShear granularShear.cpp outputFiles.cpp)
target_link_libraries(granularShear PRIVATE dem CLI11::CLI11 nlohmann_json::nlohmann_json)

# The commit of the sources, refreshed at every build (see cmake/writeGitVersion.cmake).
set(versionHeader ${CMAKE_CURRENT_BINARY_DIR}/generated/gitVersion.hpp)
add_custom_target(granularShearGitVersion
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${versionHeader}
            -P ${PROJECT_SOURCE_DIR}/cmake/writeGitVersion.cmake
    BYPRODUCTS ${versionHeader}
    COMMENT "granularShear: git version")
add_dependencies(granularShear granularShearGitVersion)
target_include_directories(granularShear PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(granularShear PRIVATE DEM_VERSION="${PROJECT_VERSION}")
