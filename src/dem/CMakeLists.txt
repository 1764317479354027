# DEM engine: Lees-Edwards simple shear of frictional soft spheres.
add_library(dem STATIC
    contactLaw.cpp
    leesEdwardsBox.cpp
    neighbourList.cpp
    forces.cpp
    integrator.cpp
    simulation.cpp
    measurements.cpp
    packing.cpp
    shearRun.cpp
    lammpsData.cpp
)
target_include_directories(dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(dem PUBLIC cxx_std_17)

# OpenMP threads for --threads; without it the engine runs single-threaded.
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
    target_link_libraries(dem PUBLIC OpenMP::OpenMP_CXX)
    target_compile_definitions(dem PUBLIC DEM_HAVE_OPENMP)
endif()
