cmake_minimum_required(VERSION 3.18)
project(granularRheologyToolkit VERSION 0.1.0 LANGUAGES CXX)

# Plain C++ parts of the toolkit: the constitutive core, the DEM engine, the
# fitter, their command-line tools and tests. The OpenFOAM library is built by
# wmake (see Allwmake) and links the core built here.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # the core is linked into an OpenFOAM .so
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

# Outputs where the OpenFOAM side (FOAM_USER_LIBBIN/APPBIN) and users find them.
# A second build tree (a debug or experimental build) should get its own
# prefix, or it overwrites the binaries that running sweeps and tests use.
set(GRANULAR_PLATFORMS ${PROJECT_SOURCE_DIR}/platforms CACHE PATH "where bin/ and lib/ go")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${GRANULAR_PLATFORMS}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${GRANULAR_PLATFORMS}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${GRANULAR_PLATFORMS}/bin)

find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

enable_testing()

# Add every immediate subfolder of the current folder that has a CMakeLists.txt
# (one tool per folder in applications/, one suite per folder in tests/).
function(add_all_subdirectories)
    file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *)
    foreach(child ${children})
        if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
            add_subdirectory(${child})
        endif()
    endforeach()
endfunction()

add_subdirectory(src)
add_subdirectory(applications)
add_subdirectory(validation/benchmarks)
add_subdirectory(tests)
