# Shares granularShear's output helpers (atomic files, progress line, gravity-tool options) and its git version header.
set(shearDir ${PROJECT_SOURCE_DIR}/applications/granularShear)
add_executable(granularSilo granularSilo.cpp ${shearDir}/outputFiles.cpp)
target_link_libraries(granularSilo PRIVATE dem CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(granularSilo PRIVATE ${shearDir} ${CMAKE_BINARY_DIR}/applications/granularShear/generated)
add_dependencies(granularSilo granularShearGitVersion)
target_compile_definitions(granularSilo PRIVATE DEM_VERSION="${PROJECT_VERSION}")
