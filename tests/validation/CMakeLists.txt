# The validation folders' own analysis, on inputs whose answer is known in
# closed form (no OpenFOAM, no DEM: seconds).
add_test(NAME validationAnalysis.siloMeshConvergence
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/siloMeshConvergence.py ${PROJECT_SOURCE_DIR})
