# A DEM tool that shares granularShear's output helpers (atomic files,
# progress line, the gravity tools' options) and its git version header.
function(add_dem_tool name)
    set(shearDir ${PROJECT_SOURCE_DIR}/applications/granularShear)
    add_executable(${name} ${name}.cpp ${shearDir}/outputFiles.cpp)
    target_link_libraries(${name} PRIVATE dem CLI11::CLI11 nlohmann_json::nlohmann_json)
    target_include_directories(${name} PRIVATE ${shearDir} ${CMAKE_BINARY_DIR}/applications/granularShear/generated)
    add_dependencies(${name} granularShearGitVersion)
    target_compile_definitions(${name} PRIVATE DEM_VERSION="${PROJECT_VERSION}")
endfunction()

# Every folder here with a CMakeLists.txt is one command-line tool.
add_all_subdirectories()
